# FREE_FALL's scene: one sphere thrown up and sideways under gravity, no walls, so no contact
# ever acts (the contact block is required by the scene format and never used). The case
# (case.yaml beside this file) sets the integrator of each point.
gravity: [0.0, 0.0, -9.81]
materials:
  - {name: solid, density: 2600.0}
contact: {k_n: 1.0e4, e_n: 1.0}
particles:
  - {position: [0.0, 0.0, 1.0], velocity: [0.5, 0.0, 2.0], radius: 0.1, material: solid}
integrator: velocity_verlet
time_step: {value: 1.0e-3}
end_time: 1.0

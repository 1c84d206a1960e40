# Two particles with one centre: no contact normal exists, so the reader refuses the scene.
materials:
  - {name: glass, density: 2500.0}
contact: {k_n: 1.0e4, e_n: 0.9}
particles:
  - {position: [0.0, 0.0, 0.0], radius: 0.01, material: glass}
  - {position: [0.0, 0.0, 0.0], radius: 0.01, material: glass}
integrator: velocity_verlet
time_step: {value: 1.0e-6}
end_time: 0.01

# DEM02's particle bouncing for a long time with frequent VTK frames: the run that the interrupt
# test stops half-way (and the end state it writes when stopped).
gravity: [0.0, 0.0, -9.81]
materials: [{name: s, density: 2600.0}]
contact: {k_n: 5.0e5, e_n: 0.9}
walls: [{box: {min: [0, 0, 0], max: [1, 1, 1]}}]
particles: [{position: [0.5, 0.5, 0.5], radius: 0.1, material: s}]
integrator: velocity_verlet
time_step: {fraction_of_collision_time: 1.0e-3}
end_time: 1.0e4
outputs:
  vtk: {folder: out/long_run, every_steps: 500}
  end_state: {file: out/long_run/end_state.txt}

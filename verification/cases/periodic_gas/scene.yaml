# PERIODIC_GAS's scene: 125 elastic glass spheres (r = 3.5 mm, solid fraction 0.10) placed at
# random in a box of 6 cm periodic along x, y and z, no walls, no gravity. The case (case.yaml
# beside this file) gives each sphere a random velocity and sets the integrator and the search.
materials:
  - {name: glass, density: 2500.0}
contact: {k_n: 1.0e4, e_n: 1.0}
periodic: {x: [0.0, 0.06], y: [0.0, 0.06], z: [0.0, 0.06]}
insert:
  - region: {box: {min: [-0.003, -0.003, -0.003], max: [0.063, 0.063, 0.063]}}
    count: 125
    radius: 0.0035
    material: glass
    seed: 5
integrator: velocity_verlet
time_step: {fraction_of_collision_time: 0.02}
end_time: 0.2
energy: true

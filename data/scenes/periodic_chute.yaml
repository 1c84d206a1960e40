# A chute of infinite extent: 400 glass spheres on a flat floor with friction, periodic along x (the
# flow) and y (across it), gravity tilted 25 degrees down the slope. `periodic:` by example
# (doc/physics.md section 19): each periodic axis with its [lo, hi); walls may only be parallel
# to the periodic axes; the insert block places particles that do not overlap through the faces.
# Open out/periodic_chute/particles.pvd in ParaView: the layer flows out at x = 0.04 and comes
# back in at x = 0.
gravity: [4.146, 0.0, -8.891]   # 9.81 m/s^2, 25 degrees from -z towards +x
materials:
  - {name: glass, density: 2500.0}
contact:
  law: linear_spring_dashpot
  k_n: 1.0e4          # N/m
  e_n: 0.6
  tangential: {law: linear, k_t_ratio: 0.8, damping: 0.5, friction: 0.5}
walls:
  - plane: {point: [0.0, 0.0, 0.0], normal: [0.0, 0.0, 1.0], name: floor}
periodic:
  x: [0.0, 0.04]
  y: [0.0, 0.04]
insert:
  - region: {box: {min: [0.0, 0.0, 0.0], max: [0.04, 0.04, 0.05]}}
    count: 400
    radius: {uniform: {min: 0.0015, max: 0.002}}
    material: glass
    seed: 1
integrator: velocity_verlet
time_step: {fraction_of_collision_time: 0.02}
end_time: 0.1
energy: true
outputs:
  vtk: {folder: out/periodic_chute, every_time: 0.01}

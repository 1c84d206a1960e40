# A rotating drum: 400 glass spheres of radius 2-3 mm poured into a horizontal drum of radius
# 5 cm and depth 3 cm that turns at 3 rad/s about its axis (y), between two end plates. The drum
# is a cylinder wall (`side: inside`) with `angular_velocity`: it stays where it is, its surface
# moves at omega x (c - point), which friction feels (doc/physics.md section 20). The spheres
# fall into the drum and are dragged up its rising side. The scene file format with a cylinder wall, by
# example: open out/rotating_drum/particles.pvd and walls.vtp in ParaView (the drum's quads carry
# surface_velocity as cell data); `vdem run` prints the energy balance with the drum's work as
# energy fed in.
gravity: [0.0, 0.0, -9.81]
materials:
  - {name: glass, density: 2500.0}
contact:
  law: linear_spring_dashpot
  k_n: 1.0e4          # N/m
  e_n: 0.5
  tangential: {law: linear, k_t_ratio: 0.8, damping: 0.5, friction: 0.5}
  rolling: {law: epsd, friction: 0.1}
walls:
  - cylinder: {point: [0.0, 0.0, 0.0], axis: [0.0, 1.0, 0.0], radius: 0.05, side: inside,
               name: drum, angular_velocity: 3.0}   # rad/s, right-handed about the axis
  - plane: {point: [0.0, 0.0, 0.0], normal: [0.0, 1.0, 0.0], name: back}
  - plane: {point: [0.0, 0.03, 0.0], normal: [0.0, -1.0, 0.0], name: front}
insert:
  - region: {cylinder: {base: [0.0, 0.0, 0.0], axis: [0.0, 1.0, 0.0], radius: 0.05, length: 0.03}}
    count: 400
    radius: {uniform: {min: 0.002, max: 0.003}}
    material: glass
    seed: 7
integrator: velocity_verlet
time_step: {fraction_of_collision_time: 0.02}
end_time: 0.5
energy: true
outputs:
  vtk: {folder: out/rotating_drum, every_time: 0.01}

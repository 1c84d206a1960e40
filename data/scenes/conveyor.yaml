# Four glass spheres of different sizes dropped on a conveyor belt: the floor's surface runs at
# 0.5 m/s along x (`surface_velocity`, in the floor's plane; the plane itself stays). Each sphere
# bounces, slides while the belt's friction drives it and spins it up, then rolls on the belt at
# 2/7 of its speed, 0.143 m/s (its angular momentum about the contact point stays zero: friction
# and the normal force act through that point; doc/physics.md section 16). The scene file format
# with a moving wall, by example: open out/conveyor/particles.pvd and walls.vtp in ParaView (the
# walls carry surface_velocity as cell data); `vdem run` prints the energy balance with the
# belt's work as energy fed in.
gravity: [0.0, 0.0, -9.81]
materials:
  - {name: glass, density: 2500.0}
contact:
  law: linear_spring_dashpot
  k_n: 1.0e5          # N/m
  e_n: 0.5
  tangential: {law: linear, k_t_ratio: 0.8, damping: 0.5, friction: 0.4}
walls:
  - plane: {point: [0.0, 0.0, 0.0], normal: [0.0, 0.0, 1.0], name: belt,
            surface_velocity: [0.5, 0.0, 0.0]}   # m/s, in the plane
particles:
  - {position: [0.0, 0.00, 0.020], radius: 0.005, material: glass}
  - {position: [0.0, 0.03, 0.015], radius: 0.003, material: glass}
  - {position: [0.0, 0.06, 0.025], radius: 0.006, material: glass}
  - {position: [0.0, 0.09, 0.010], radius: 0.004, material: glass}
integrator: velocity_verlet
time_step: {fraction_of_collision_time: 0.02}
end_time: 0.4
energy: true
outputs:
  vtk: {folder: out/conveyor, every_time: 0.005}
  trajectory_csv: {file: out/conveyor/trajectory.csv, every_time: 0.005}

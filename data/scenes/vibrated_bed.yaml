# A vibrated bed with a paddle: 300 glass spheres of radius 1.5-2 mm in a box 4 x 4 cm whose
# floor shakes up and down at 25 Hz with an amplitude of 1.2 mm (Gamma = A (2 pi f)^2 / g = 3:
# the floor throws the bed up once a cycle), stirred by a paddle that turns about the vertical
# at 5 rad/s. Walls that move as a whole take a `motion` (doc/physics.md section 23), from their
# pose as written at t = 0: a plane or a cylinder a steady `velocity` and a vibration
# (`amplitude`, `frequency`), a mesh these and a rotation (`angular_velocity` about `center`).
# The scene file format with moving walls, by example: open out/vibrated_bed/particles.pvd and
# walls.pvd in ParaView (the walls are a series of their own, one frame per particle frame,
# with each wall's velocity as surface_velocity); `vdem run` prints the energy balance with the
# walls' work as energy fed in. Its error, some 3 % of the initial energy at this step, is
# velocity Verlet's at impacts (its dashpot sees the half-step velocity): it halves with the
# step (0.033, 0.016 and 0.0082 of it at 0.02, 0.01 and 0.005 of the collision time;
# doc/physics.md section 15). tests/paraview/check_moving_walls.py checks the walls.pvd this
# writes with the floor's amplitude and frequency, the paddle's rate and corner, end_time and the
# frame interval written here: change them together.
gravity: [0.0, 0.0, -9.81]
materials:
  - {name: glass, density: 2500.0}
contact:
  law: linear_spring_dashpot
  k_n: 1.0e4          # N/m
  e_n: 0.6
  tangential: {law: linear, k_t_ratio: 0.8, damping: 0.5, friction: 0.4}
walls:
  - plane: {point: [0.0, 0.0, 0.0], normal: [0.0, 0.0, 1.0], name: floor,
            motion: {amplitude: [0.0, 0.0, 0.0012], frequency: 25.0}}   # m, Hz
  - plane: {point: [-0.02, 0.0, 0.0], normal: [1.0, 0.0, 0.0], name: x_min}
  - plane: {point: [0.02, 0.0, 0.0], normal: [-1.0, 0.0, 0.0], name: x_max}
  - plane: {point: [0.0, -0.02, 0.0], normal: [0.0, 1.0, 0.0], name: y_min}
  - plane: {point: [0.0, 0.02, 0.0], normal: [0.0, -1.0, 0.0], name: y_max}
  # A paddle: a vertical blade 3 cm wide and 1.5 cm tall, two triangles, turning about the box's
  # axis; 7 mm above the floor, so that the largest sphere (4 mm) fits below it even where the
  # floor is highest (1.2 mm up).
  - mesh:
      name: paddle
      vertices: [[-0.015, 0.0, 0.007], [0.015, 0.0, 0.007], [0.015, 0.0, 0.022],
                 [-0.015, 0.0, 0.022]]
      faces: [[0, 1, 2], [0, 2, 3]]
      motion: {angular_velocity: [0.0, 0.0, 5.0], center: [0.0, 0.0, 0.0]}   # rad/s, m
insert:
  - region: {box: {min: [-0.02, -0.02, 0.025], max: [0.02, 0.02, 0.065]}}
    count: 300
    radius: {uniform: {min: 0.0015, max: 0.002}}
    material: glass
    seed: 3
integrator: velocity_verlet
time_step: {fraction_of_collision_time: 0.02}
end_time: 0.4
energy: true
outputs:
  vtk: {folder: out/vibrated_bed, every_time: 0.01}

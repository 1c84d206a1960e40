# A sphere set sliding on a rough floor (MFIX verification manual, DEM04): d = 1 mm,
# rho = 1e4 kg/m^3, u0 = 0.1 m/s, no spin, k_t = k_n, e = 1, mu = 0.4. Friction decelerates it
# at mu g while its torque spins it up, until it rolls at 5/7 u0 after t_s = 2 u0 / (7 mu g)
# = 7.3 ms (doc/physics.md section 9). The scene file format with friction, by example; open
# out/slip_roll/particles.pvd in ParaView and colour by angular_velocity.
gravity: [0.0, 0.0, -9.81]
materials:
  - {name: dem04_solid, density: 1.0e4}
contact:
  law: linear_spring_dashpot
  k_n: 1.0e4          # N/m
  e_n: 1.0
  tangential:
    law: linear       # spring + dashpot with a Coulomb limit and history (Cundall-Strack)
    k_t_ratio: 1.0    # k_t / k_n (MFIX's KT_FAC); or k_t in N/m
    damping: 0.0      # eta_t / eta_n (MFIX's DES_ETAT_FAC); 0 by default
    friction: 0.4     # particle-particle mu
    friction_wall: 0.4 # particle-wall mu (default: friction)
walls:
  - plane: {point: [0.0, 0.0, 0.0], normal: [0.0, 0.0, 1.0], name: floor}
particles:
  # Resting on the floor at its static overlap m g / k_n = 5.1365e-9 m.
  - {position: [0.0, 0.0, 4.999948635e-4], velocity: [0.1, 0.0, 0.0],
     angular_velocity: [0.0, 0.0, 0.0], radius: 5.0e-4, material: dem04_solid}
allow_initial_overlap: true
integrator: velocity_verlet
time_step: {value: 1.0e-6}
end_time: 0.02
outputs:
  vtk: {folder: out/slip_roll, every_time: 5.0e-4, format: binary}
  trajectory_csv: {file: out/slip_roll/trajectory.csv, every_time: 5.0e-4}

# A silo discharging through an orifice: 800 glass spheres of radius 1.5 mm poured into a
# cylinder of radius 30 mm (a `cylinder` wall, `side: inside`) whose floor is a plate with a
# circular opening of radius 8 mm at its centre (a plane's `opening`: a two-sided plate, its rim an
# edge). Below the floor an outlet takes out every sphere that has fallen through (`outlets`, a
# half-space) and the discharge file logs each as it leaves (doc/physics.md section 21): the
# discharge rate is the slope of its cumulative mass. Open out/silo/particles.pvd and walls.vtp
# in ParaView.
gravity: [0.0, 0.0, -9.81]
materials:
  - {name: glass, density: 2500.0}
contact:
  law: linear_spring_dashpot
  k_n: 2.0e3          # N/m
  e_n: 0.5
  tangential: {law: linear, k_t_ratio: 0.8, damping: 0.5, friction: 0.5}
walls:
  - cylinder: {point: [0.0, 0.0, 0.0], axis: [0.0, 0.0, 1.0], radius: 0.03, side: inside,
               name: silo}
  - plane: {point: [0.0, 0.0, 0.0], normal: [0.0, 0.0, 1.0], name: floor, opening: 0.008}
insert:
  - region: {cylinder: {base: [0.0, 0.0, 0.01], axis: [0.0, 0.0, 1.0], radius: 0.03, length: 0.1}}
    count: 800
    radius: 0.0015
    material: glass
    seed: 3
outlets:
  - {name: below, region: {half_space: {point: [0.0, 0.0, -0.02], normal: [0.0, 0.0, -1.0]}}}
integrator: velocity_verlet
time_step: {fraction_of_collision_time: 0.02}
end_time: 0.4
energy: true
outputs:
  vtk: {folder: out/silo, every_time: 0.01}
  discharge_csv: {file: out/silo/discharge.csv}

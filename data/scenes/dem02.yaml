# MFIX verification manual, case DEM02: a smooth sphere (d = 0.2 m, rho = 2600 kg/m^3) released
# at rest with its centre 0.5 m above the floor of a 1 m box, under gravity only. The case's
# sweep (verification/cases/dem02_bouncing_particle/case.yaml) overrides k_n and e_n; these are
# the values of one point, for `vdem run`. Open out/dem02/particles.pvd in ParaView
# (doc/paraview.md).
gravity: [0.0, 0.0, -9.81]
materials:
  - {name: dem02_solid, density: 2600.0}
contact:
  law: linear_spring_dashpot
  k_n: 5.0e5          # N/m, particle-particle and (no "wall" block) particle-wall
  e_n: 0.9
  end_of_contact: pull
walls:
  - box: {min: [0.0, 0.0, 0.0], max: [1.0, 1.0, 1.0]}
particles:
  - {position: [0.5, 0.5, 0.5], velocity: [0.0, 0.0, 0.0], radius: 0.1, material: dem02_solid}
integrator: velocity_verlet
time_step: {fraction_of_collision_time: 5.0e-4}
end_time: 3.0   # the run ends at the first step at or past it (doc/paraview.md)
outputs:
  vtk: {folder: out/dem02, every_time: 0.01, format: binary}   # 301 frames, 100 per second
  trajectory_csv: {file: out/dem02/trajectory.csv, every_time: 0.01}

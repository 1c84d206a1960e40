# A bed poured from insertion: 2000 glass spheres of log-normal radii (median 1.5 mm, sigma 0.2,
# by number) placed at random in the upper part of a box, above steel spheres of radius 2 mm at
# a solid fraction of 0.15 (645 of them: the first count whose volume reaches 0.15 of the
# region's), all at rest, then falling under gravity. The `insert:`
# blocks by example (doc/physics.md section 17): a region (box or cylinder), a count or a
# solid fraction, a radius (a number, or uniform / normal / log_normal / list), a material, an
# optional velocity, and the seed that makes the placement reproducible. Open
# out/insert_bed/particles.pvd in ParaView and colour by radius. The bed as the run leaves it
# is out/insert_bed/bed.txt (outputs.end_state), a particle file whose header gives the
# `particles:` line of a scene that starts from it.
gravity: [0.0, 0.0, -9.81]
materials:
  - {name: glass, density: 2500.0}
  - {name: steel, density: 7800.0}
contact:
  law: linear_spring_dashpot
  k_n: 1.0e4          # N/m
  e_n: 0.5
  tangential: {law: linear, k_t_ratio: 0.8, damping: 0.5, friction: 0.4}
walls:
  - box: {min: [0.0, 0.0, 0.0], max: [0.06, 0.06, 0.2]}
insert:
  - region: {box: {min: [0.0, 0.0, 0.0], max: [0.06, 0.06, 0.04]}}
    solid_fraction: 0.15
    radius: 0.002
    material: steel
    seed: 1
  - region: {box: {min: [0.0, 0.0, 0.05], max: [0.06, 0.06, 0.2]}}
    count: 2000
    radius: {log_normal: {median: 0.0015, sigma: 0.2}}   # truncated at e^(+-6 sigma) by default
    material: glass
    seed: 2
integrator: velocity_verlet
time_step: {fraction_of_collision_time: 0.02}
end_time: 0.05
outputs:
  vtk: {folder: out/insert_bed, every_time: 0.005}
  end_state: {file: out/insert_bed/bed.txt}

# The many-particle settling benchmark (its definition and LAMMPS inputs are copied into
# bench/settling/): 10,000 spheres, d = 1 mm, rho = 2500 kg/m^3, at rest on a jittered lattice
# inside walls x = 0, L and y = 0, L (L = 20 d) and a floor, open top, under gravity.
# Frictionless linear spring-dashpot, k_n = 1000 N/m, e_n = 0.5, force may pull; dt = t_c/50 of a
# particle pair (m* = m/2); velocity Verlet; Verlet lists with a skin of 0.1 d.
# The particle file is generated, bit for bit, by `bench/settling/gen_scene.py 10000 20`
# (tools/bench/settling.py does it).
gravity: [0.0, 0.0, -9.81]
materials:
  - {name: bench_glass, density: 2500.0}
contact: {law: linear_spring_dashpot, k_n: 1000.0, e_n: 0.5, end_of_contact: pull}
walls:
  - plane: {point: [0, 0, 0], normal: [1, 0, 0], name: x_min}
  - plane: {point: [0.02, 0, 0], normal: [-1, 0, 0], name: x_max}
  - plane: {point: [0, 0, 0], normal: [0, 1, 0], name: y_min}
  - plane: {point: [0, 0.02, 0], normal: [0, -1, 0], name: y_max}
  - plane: {point: [0, 0, 0], normal: [0, 0, 1], name: floor}
particles: {file: settling_10k.xyzr, material: bench_glass}
neighbor_search: {method: verlet_list, skin: 1.0e-4}
integrator: velocity_verlet
time_step: {fraction_of_collision_time: 0.02}
end_time: 0.01646   # 10,000 of LAMMPS' steps (bench/settling/params.py: t_c/50 of the damped contact);
                    # 10,240 of vdem's, whose t_c is the undamped half-period (2.4 % shorter)

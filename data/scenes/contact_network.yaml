# A small frictional bed for the contact network (doc/paraview.md): 45 glass spheres, d = 10 mm,
# rho = 2500 kg/m^3, dropped from a jittered 3 x 3 x 5 lattice into a 36 mm square box and left
# to settle under gravity. Linear spring-dashpot, k_n = 1000 N/m, e_n = 0.3, clamped at zero force
# (a sliding contact then exerts |F_t| = mu F_n exactly), with linear friction
# (k_t = k_n, mu = 0.5 between spheres, 0.3 against the walls); velocity Verlet at 2 % of the
# pair collision time. The lattice: sphere n (0..44) of layer k = n / 9, column ix = n % 3, row
# iy = (n / 3) % 3 at x = 6 + 12 ix + 0.9 sin(1.7 n + 0.3), y = 6 + 12 iy + 0.9 cos(2.3 n + 0.1),
# z = 6 + 12 k (mm, rounded to 1 um). Writes the particles and, with `contacts: true`, the
# contact network beside them: open out/contact_network/contacts.pvd in ParaView.
gravity: [0.0, 0.0, -9.81]
materials:
  - {name: glass, density: 2500.0}
contact:
  law: linear_spring_dashpot
  k_n: 1000.0
  e_n: 0.3
  end_of_contact: clamp   # no attraction: the Coulomb bound is the normal force itself
  tangential: {law: linear, k_t_ratio: 1.0, damping: 0.5, friction: 0.5, friction_wall: 0.3}
walls:
  - plane: {point: [0, 0, 0], normal: [0, 0, 1], name: floor}
  - plane: {point: [0, 0, 0], normal: [1, 0, 0], name: x_min}
  - plane: {point: [0.036, 0, 0], normal: [-1, 0, 0], name: x_max}
  - plane: {point: [0, 0, 0], normal: [0, 1, 0], name: y_min}
  - plane: {point: [0, 0.036, 0], normal: [0, -1, 0], name: y_max}
particles:
  - {position: [0.006266, 0.006896, 0.006000], radius: 0.005, material: glass}
  - {position: [0.018818, 0.005336, 0.006000], radius: 0.005, material: glass}
  - {position: [0.029523, 0.005989, 0.006000], radius: 0.005, material: glass}
  - {position: [0.005305, 0.018679, 0.006000], radius: 0.005, material: glass}
  - {position: [0.018656, 0.017107, 0.006000], radius: 0.005, material: glass}
  - {position: [0.030526, 0.018511, 0.006000], radius: 0.005, material: glass}
  - {position: [0.005208, 0.030211, 0.006000], radius: 0.005, material: glass}
  - {position: [0.017678, 0.029207, 0.006000], radius: 0.005, material: glass}
  - {position: [0.030875, 0.030846, 0.006000], radius: 0.005, material: glass}
  - {position: [0.006097, 0.005666, 0.018000], radius: 0.005, material: glass}
  - {position: [0.017100, 0.005599, 0.018000], radius: 0.005, material: glass}
  - {position: [0.030135, 0.006868, 0.018000], radius: 0.005, material: glass}
  - {position: [0.006865, 0.017244, 0.018000], radius: 0.005, material: glass}
  - {position: [0.017642, 0.018139, 0.018000], radius: 0.005, material: glass}
  - {position: [0.029227, 0.018571, 0.018000], radius: 0.005, material: glass}
  - {position: [0.006557, 0.029101, 0.018000], radius: 0.005, material: glass}
  - {position: [0.018629, 0.030628, 0.018000], radius: 0.005, material: glass}
  - {position: [0.029281, 0.030063, 0.018000], radius: 0.005, material: glass}
  - {position: [0.005556, 0.005289, 0.030000], radius: 0.005, material: glass}
  - {position: [0.018834, 0.006885, 0.030000], radius: 0.005, material: glass}
  - {position: [0.030229, 0.005532, 0.030000], radius: 0.005, material: glass}
  - {position: [0.005107, 0.017739, 0.030000], radius: 0.005, material: glass}
  - {position: [0.018001, 0.018816, 0.030000], radius: 0.005, material: glass}
  - {position: [0.030892, 0.017174, 0.030000], radius: 0.005, material: glass}
  - {position: [0.005769, 0.030285, 0.030000], radius: 0.005, material: glass}
  - {position: [0.017167, 0.030447, 0.030000], radius: 0.005, material: glass}
  - {position: [0.030445, 0.029120, 0.030000], radius: 0.005, material: glass}
  - {position: [0.006718, 0.006726, 0.042000], radius: 0.005, material: glass}
  - {position: [0.017370, 0.005913, 0.042000], radius: 0.005, material: glass}
  - {position: [0.029444, 0.005390, 0.042000], radius: 0.005, material: glass}
  - {position: [0.006774, 0.018900, 0.042000], radius: 0.005, material: glass}
  - {position: [0.018356, 0.017411, 0.042000], radius: 0.005, material: glass}
  - {position: [0.029135, 0.017886, 0.042000], radius: 0.005, material: glass}
  - {position: [0.005867, 0.030742, 0.042000], radius: 0.005, material: glass}
  - {position: [0.018900, 0.029126, 0.042000], radius: 0.005, material: glass}
  - {position: [0.029901, 0.030423, 0.042000], radius: 0.005, material: glass}
  - {position: [0.005126, 0.006310, 0.054000], radius: 0.005, material: glass}
  - {position: [0.018324, 0.005163, 0.054000], radius: 0.005, material: glass}
  - {position: [0.030791, 0.006805, 0.054000], radius: 0.005, material: glass}
  - {position: [0.005472, 0.017765, 0.054000], radius: 0.005, material: glass}
  - {position: [0.017345, 0.017509, 0.054000], radius: 0.005, material: glass}
  - {position: [0.030697, 0.018890, 0.054000], radius: 0.005, material: glass}
  - {position: [0.006475, 0.029306, 0.054000], radius: 0.005, material: glass}
  - {position: [0.017181, 0.030036, 0.054000], radius: 0.005, material: glass}
  - {position: [0.029736, 0.030647, 0.054000], radius: 0.005, material: glass}
neighbor_search: {method: cell_list}
integrator: velocity_verlet
time_step: {fraction_of_collision_time: 0.02}
end_time: 3.0
outputs:
  vtk: {folder: out/contact_network, every_time: 0.05, format: binary, contacts: true}

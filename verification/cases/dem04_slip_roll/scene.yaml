# DEM04's scene (MFIX verification manual, DEM04; MFiX 21.3 deck tests/dem/DEM04): a sphere,
# d = 1 mm, rho = 1e4 kg/m^3, set sliding at u0 = 0.1 m/s without spin on the floor y = 0, gravity
# along -y (MFIX's vertical in this case), k_n = k_t = 1e4 N/m, e = 1 (no dashpots), mu = 0.2.
# The case (case.yaml beside this file) sets mu, the gravity's magnitude, the integrator, the
# step, the floor's orientation and where the sphere starts (it re-places the centre at the
# resting overlap m g / k_n of the run's g); these are the values of one point, for `vdem run`.
gravity: [0.0, -9.81, 0.0]
materials:
  - {name: dem04_solid, density: 1.0e4}
contact:
  law: linear_spring_dashpot
  k_n: 1.0e4          # N/m (MFIX's KN, KN_W)
  e_n: 1.0
  end_of_contact: pull
  tangential:
    law: linear
    k_t_ratio: 1.0    # MFIX's KT_FAC, KT_W_FAC
    damping: 1.0      # MFIX's DES_ETAT_FAC; eta_n = 0 at e = 1, so no dashpot either way
    friction: 0.2
walls:
  - plane: {point: [0.0, 0.0, 0.0], normal: [0.0, 1.0, 0.0], name: floor}
particles:
  # At the resting overlap m g / k_n = 5.1365e-9 m for g = 9.81.
  - {position: [0.001, 4.999948635e-4, 0.5], velocity: [0.1, 0.0, 0.0],
     angular_velocity: [0.0, 0.0, 0.0], radius: 5.0e-4, material: dem04_solid}
allow_initial_overlap: true
integrator: velocity_verlet
time_step: {fraction_of_collision_time: 1.0e-2}
end_time: 0.02

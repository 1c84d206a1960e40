# Chung and Ooi 2011, test 8: a spinning sphere striking head-on a sphere five times larger and
# a thousand times denser, at 0.2 m/s with initial spins from 0.175 to 21 rad/s, Hertz-Mindlin
# with Coulomb friction, no gravity; beside it the same sphere and incidence on the rigid plane.
# Run by the shared oblique shape (verification/cases/oblique/). Tolerances are explained in
# README.md beside this file.
name: CHUNG_OOI_8
requirement: >-
  A sphere of radius 0.1 m spinning at 0.175 to 21 rad/s and striking head-on at 0.2 m/s a sphere
  of radius 0.5 m and 1000 times its density (aluminium alloy and nylon, mu = 0.4, e = 0.5) shall
  rebound with the normalised rebound slip psi2 and spin Omega of an independent fine integration
  of the same contact within the integrator's error, with the tangential velocity of rigid-body
  theory where it slides throughout, and with the normalised rebound of the same impact on a
  rigid plane within the derived limit of the two contacts' difference.
source: >-
  Chung and Ooi 2011 (Granular Matter 13:643), test 8; Maw, Barber and Fawcett 1976 (Wear 38:101);
  doc/physics.md sections 9, 10 and 13
shape: oblique
settings:
  partner: sphere
  partner_sphere: {radius_ratio: 5.0, density_ratio: 1000.0, spin: none}
  wall_twin: rigid_plane
  sphere: {radius: 0.1}
  materials:              # Chung and Ooi's test 8 (both spheres of the one material)
    al_alloy: {density: 2700.0, youngs_modulus: 7.0e10, poisson_ratio: 0.33}
    nylon: {density: 1000.0, youngs_modulus: 2.5e9, poisson_ratio: 0.40}
  normal_speed: 0.2       # m/s
  friction: 0.4
  restitution: 0.5
  normal: [0.2, 0.9, -0.3]
  integrator: velocity_verlet
  steps_per_contact: 1000
  reference_steps_per_scale: 400
tolerances:
  # velocity Verlet at t_c / 1000; worst measured over the 28 points in brackets (README)
  reference_convergence: 1.0e-8   # (4.7e-10)
  psi2: 1.0e-2                    # (5.8e-3, nylon 21 rad/s)
  omega: 7.5e-3                   # (4.2e-3, nylon 21 rad/s)
  rebound_angle_deg: 0.3          # contact point (0.19, nylon 4 rad/s)
  centre_angle_deg: 3.0e-2        # (1.4e-2)
  normal_restitution: 4.0e-4      # (2.2e-4)
  energy_relative: 4.0e-4         # (2.5e-4)
  rigid_tangential_over_normal_speed: 1.5e-2  # (8.3e-3; the reference 7.9e-3: as CHUNG_OOI_6)
  coulomb_impulse: 1.0e-6         # at most -7.5e-3 measured
  lever: 1.0e-9
  # The two simulations' difference beyond the derived bound: the line of centres turns by
  # about v_t' t_c / (2 (r1 + r2)), up to 8e-4 in psi2 (README); measured at most -1.0e-4.
  wall_agreement_psi2: 2.0e-3
  wall_agreement_omega: 2.0e-3
sweep:
  label: "{material}.w0_{w0}"
  material: [al_alloy, nylon]
  w0: [0.175, 0.5, 1, 1.5, 2, 2.5, 3, 3.5, 4, 5, 7, 10, 15, 21]

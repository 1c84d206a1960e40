# Chung and Ooi 2011, test 6: a spinning sphere striking a rigid plane head-on at 0.2 m/s with
# initial spins from 0.175 to 21 rad/s, Hertz-Mindlin with Coulomb friction, no gravity. Run by
# the shared oblique shape (verification/cases/oblique/). Tolerances are explained in README.md
# beside this file.
name: CHUNG_OOI_6
requirement: >-
  A sphere of radius 0.1 m spinning at 0.175 to 21 rad/s and striking a rigid plane head-on at
  0.2 m/s (aluminium alloy and nylon, mu = 0.4, e = 0.5) shall rebound with the normalised
  rebound slip psi2 and spin Omega and the rebound angles of an independent fine integration of
  the same Hertz-Mindlin contact within the integrator's error at its step, and where the
  contact slides throughout (w0 >= 4.2 rad/s) with the tangential velocity of rigid-body impact
  theory.
source: >-
  Chung and Ooi 2011 (Granular Matter 13:643), test 6; Maw, Barber and Fawcett 1976 (Wear 38:101);
  doc/physics.md sections 9, 10 and 13
shape: oblique
settings:
  partner: rigid_plane
  sphere: {radius: 0.1}
  materials:              # Chung and Ooi's test 6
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
  psi2: 1.0e-2                    # (5.3e-3, nylon 10 rad/s)
  omega: 7.5e-3                   # (3.8e-3, nylon 10 rad/s)
  rebound_angle_deg: 0.3          # contact point (0.17, nylon 4 rad/s: v_s' near 0)
  centre_angle_deg: 3.0e-2        # (1.6e-2)
  normal_restitution: 2.0e-4      # (9.5e-5: velocity Verlet with the e = 0.5 dashpot)
  energy_relative: 4.0e-4         # (2.3e-4)
  # Rigid theory slides throughout (5 rad/s and up) but the compliant contact sticks for a while
  # early in the loading (Mindlin's dashpot, README): the simulation 8.4e-3 below rigid theory,
  # the reference 7.9e-3.
  rigid_tangential_over_normal_speed: 1.5e-2
  coulomb_impulse: 1.0e-6         # at most -7.4e-3 measured
  lever: 1.0e-9
sweep:
  label: "{material}.w0_{w0}"
  material: [al_alloy, nylon]
  w0: [0.175, 0.5, 1, 1.5, 2, 2.5, 3, 3.5, 4, 5, 7, 10, 15, 21]
study:
  point: al_alloy.w0_1
  max_fraction: 0.02
  min_fraction: 5.0e-4
  count: 10
  fit_below: 0.01
  expected_order: {velocity_verlet: 1.0, symplectic_euler: 1.0, adams_bashforth_mfix: 1.0}
  order_tolerance: 0.3
  why: >-
    Micro-slip with a spin (Al alloy, 1 rad/s, psi1 = -1.67: five stick-slip switches in the
    reference) and e = 0.5: Mindlin's and Hertz's
    dashpots see a velocity half a step old in velocity Verlet (doc/physics.md section 3), so
    all three schemes are first order here (measured 1.03, 1.03, 0.97); an elastic contact is second
    order (CHUNG_OOI_5's study). Errors as CHUNG_OOI_5's.

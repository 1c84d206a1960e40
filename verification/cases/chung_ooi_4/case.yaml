# Chung and Ooi 2011, test 4: a sphere striking a rigid plane at 3.9 m/s and 5 to 85 degrees from
# the normal, Hertz with Mindlin's tangential stiffness and Coulomb friction, no gravity. No C++
# of its own: the shared oblique shape (verification/cases/oblique/) runs it. Tolerances are
# explained in README.md beside this file.
name: CHUNG_OOI_4
requirement: >-
  A sphere striking a rigid plane at a constant speed of 3.9 m/s and incident angles from 5 to 85
  degrees (alumina and aluminium alloy, mu = 0.092, e = 0.98) shall rebound with the normalised
  rebound slip psi2 and spin Omega of Maw, Barber and Fawcett, and the contact point's and the
  centre's rebound angles, of an independent fine integration of the same Hertz-Mindlin contact
  within the integrator's error at its step, and where the contact slides throughout with the
  tangential velocity of rigid-body impact theory.
source: >-
  Chung and Ooi 2011 (Granular Matter 13:643), test 4; Maw, Barber and Fawcett 1976 (Wear 38:101)
  for rigid-body theory and the normalised variables; doc/physics.md sections 9, 10 and 13
shape: oblique
settings:
  partner: rigid_plane    # infinite modulus, as CHUNG_OOI_3 (README: why)
  sphere: {radius: 0.0025}
  materials:              # Chung and Ooi's test 4
    alumina: {density: 4000.0, youngs_modulus: 3.8e11, poisson_ratio: 0.23}
    al_alloy: {density: 2700.0, youngs_modulus: 7.0e10, poisson_ratio: 0.33}
  speed: 3.9              # m/s, at every angle
  friction: 0.092
  restitution: 0.98       # the damped Hertz law's e_n, and Mindlin's dashpot from it
  normal: [0.2, 0.9, -0.3]  # the plane's inward normal: any direction
  integrator: velocity_verlet
  steps_per_contact: 1000   # dt = (elastic Hertz contact time at the point's v_n) / this
  reference_steps_per_scale: 400  # the fine integration's largest step (and half of it)
tolerances:
  # velocity Verlet at t_c / 1000; worst measured over the 34 points in brackets (README)
  reference_convergence: 1.0e-8   # the fine integration's change from N to 2N steps (1.8e-9)
  psi2: 1.5e-3                    # (8.2e-4, Al alloy 5 deg)
  omega: 1.0e-3                   # (5.8e-4, Al alloy 5 deg)
  rebound_angle_deg: 7.5e-3       # contact point (4.3e-3, Al alloy 5 deg)
  centre_angle_deg: 2.5e-3        # (1.2e-3, Al alloy 5 deg)
  normal_restitution: 5.0e-6      # (2.6e-6)
  energy_relative: 7.5e-6         # (4.0e-6)
  # Rigid theory slides throughout (35 deg and up): the simulation 6.1e-6, the reference 1.5e-6
  # (Mindlin's dashpot's stick phases, README).
  rigid_tangential_over_normal_speed: 1.0e-5
  coulomb_impulse: 1.0e-6         # |P_t| / (mu P_n) - 1: at most -2.5e-5 measured
  lever: 1.0e-9                   # round-off: the torque is the lever times the force each step
sweep:
  label: "{material}.theta_{theta}"
  material: [alumina, al_alloy]
  theta: [5, 10, 15, 20, 25, 30, 35, 40, 45, 50, 55, 60, 65, 70, 75, 80, 85]

# Chung and Ooi 2011, test 5: a small sphere striking a rigid plane at a constant normal speed of
# 5 m/s with tangential velocities from 0.1 to 21 m/s, Hertz-Mindlin with Coulomb friction, no
# gravity. Run by the shared oblique shape (verification/cases/oblique/). Tolerances are
# explained in README.md beside this file.
name: CHUNG_OOI_5
requirement: >-
  A sphere of radius 10 um striking a rigid plane at a normal speed of 5 m/s with tangential
  velocities from 0.1 to 21 m/s (steel and polyethylene, mu = 0.3, e = 1) shall rebound with the
  normalised rebound slip psi2 and spin Omega and the rebound angles of an independent fine
  integration of the same Hertz-Mindlin contact within the integrator's error at its step, and
  where the contact slides throughout (v_t >= 10.5 m/s) with the tangential velocity of
  rigid-body impact theory.
source: >-
  Chung and Ooi 2011 (Granular Matter 13:643), test 5; Maw, Barber and Fawcett 1976 (Wear 38:101);
  doc/physics.md sections 9, 10 and 13
shape: oblique
settings:
  partner: rigid_plane
  sphere: {radius: 1.0e-5}
  materials:              # Chung and Ooi's test 5
    steel: {density: 7850.0, youngs_modulus: 2.08e11, poisson_ratio: 0.30}
    polyethylene: {density: 1400.0, youngs_modulus: 1.0e9, poisson_ratio: 0.40}
  normal_speed: 5.0       # m/s
  friction: 0.3
  restitution: 1.0
  normal: [0.2, 0.9, -0.3]
  integrator: velocity_verlet
  steps_per_contact: 1000
  reference_steps_per_scale: 400
tolerances:
  # velocity Verlet at t_c / 1000; worst measured over the 34 points in brackets (README)
  reference_convergence: 1.0e-8   # (1.7e-9)
  psi2: 1.5e-3                    # (7.2e-4, polyethylene 0.5 m/s)
  omega: 1.0e-3                   # (5.1e-4, polyethylene 0.5 m/s)
  rebound_angle_deg: 2.0e-2       # contact point (1.2e-2, polyethylene 0.5 m/s)
  centre_angle_deg: 7.5e-3        # (3.5e-3)
  normal_restitution: 5.0e-8      # (1.5e-8: e = 1, no dashpot)
  energy_relative: 2.0e-5         # (9.4e-6)
  # e = 1, no dashpot: sliding throughout, the Coulomb impulse is mu P_n to round-off, in the
  # simulation (2.1e-14) and in the reference (7.1e-14).
  rigid_tangential_over_normal_speed: 1.0e-12
  coulomb_impulse: 1.0e-12        # (3.5e-14)
  lever: 1.0e-9
sweep:
  label: "{material}.vt_{v_t}"
  material: [steel, polyethylene]
  v_t: [0.1, 0.5, 1, 2, 3, 4, 5, 6, 7, 8, 9, 10, 11, 12, 14, 17, 21]
study:
  point: steel.vt_2
  max_fraction: 0.02
  min_fraction: 5.0e-4
  count: 10
  fit_below: 0.01
  expected_order: {velocity_verlet: 2.0, symplectic_euler: 2.0, adams_bashforth_mfix: 1.0}
  order_tolerance: 0.3
  why: >-
    Micro-slip (steel, 2 m/s: psi1 = 1.33, above the initial-stick limit 0.81, so the contact
    slides first, then sticks and slides again: three switches in the reference). e = 1, no dashpot: velocity Verlet is second order (measured 1.98); symplectic
    Euler gives the same positions and, once the contact is over, the same velocities when the
    forces depend on positions and the history only (DEM05's study), so 1.98 as well; MFIX's
    Adams-Bashforth first order (0.99). Errors: the worst over four phases of first touch in the
    step of v_n', v_t' and r w' against the fine integration, in units of v_n.

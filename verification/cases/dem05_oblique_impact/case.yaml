# DEM05, MFIX's oblique impact of an alumina sphere on a wall (Kharaz, Gorham and Salman 2001).
# Read by dem05.cpp; tolerances are explained in README.md beside this file.
name: DEM05
requirement: >-
  An elastic alumina sphere striking a wall at 3.9 m/s and 0 to 65 degrees from the normal with
  Coulomb friction (mu = 0.092) shall rebound with the centre's and the contact point's rebound
  angles, the spin and the tangential restitution of an independent fine integration of the same
  contact (linear spring-dashpot with a Cundall-Strack spring, or Hertz with Mindlin's no-slip
  stiffness) within the integrator's error at its step, and, where the contact slides
  throughout, with the tangential velocity of rigid-body impact theory; likewise against an
  equal sphere.
source: >-
  MFIX verification manual, DEM05 (oblique particle collision); Kharaz, Gorham and Salman 2001
  (Powder Technol. 120:281) for the experiment; Maw, Barber and Fawcett 1976 (Wear 38:101) for
  rigid-body theory; doc/physics.md sections 9 and 10
settings:
  sphere: {radius: 0.0025, density: 4000.0, speed: 3.9, youngs_modulus: 3.8e11,
           poisson_ratio: 0.23}
  wall: {youngs_modulus: 7.0e10, poisson_ratio: 0.25}   # the Hertz wall (MFIX's E_w, nu_w)
  normal: [0.2, 0.9, -0.3]      # the wall's inward normal: any direction
  friction: 0.092
  lsd: {k_n: 1.72e7, k_t: 1.48e7}  # N/m, MFIX's KN and KT (KT_FAC = 1.48/1.72)
  integrator: velocity_verlet
  time_step: {steps_per_contact: 1000}  # dt = (contact time at 3.9 m/s head on) / this
  reference_steps_per_scale: 400  # the fine integration's largest step (and half of it)
  mfix_table: data/mfix-reference/DEM05_AUTOTEST_POST_ALPHA.dat
tolerances:
  # The fine integration's change from N to 2N steps per scale (measured 1.2e-10, Hertz 7.5 deg).
  reference_convergence: 1.0e-9
  # Round-off: sliding throughout, the Coulomb bound's impulse is the normal impulse exactly, so
  # v_t' = v_t - mu (v_n + v_n') whatever the step (measured 4.4e-15).
  rigid_tangential_over_speed: 1.0e-12
variants:
  default:
    tolerances:  # velocity Verlet at t_c / 1000; worst measured over the 62 points (README)
      rebound_angle_deg: 1.0e-2        # 6.5e-3 (contact point, LSD 2.5 deg); centre 1.9e-3
      spin_over_speed: 1.5e-4          # r w' / v: 8.1e-5 (LSD 2.5 deg)
      tangential_restitution: 1.5e-3   # v_t' / v_t: 7.4e-4 (LSD 2.5 deg)
      normal_restitution: 1.0e-7       # 3.0e-8 (Hertz 7.5 deg)
      energy_relative: 3.0e-6          # E'/E - 1 against the integration's: 1.5e-6 (worst point)
  symplectic_euler:
    integrator: symplectic_euler     # the same trajectory as velocity Verlet here (README)
    tolerances:
      rebound_angle_deg: 1.0e-2
      spin_over_speed: 1.5e-4
      tangential_restitution: 1.5e-3
      normal_restitution: 1.0e-7
      energy_relative: 3.0e-6
  mfix:
    integrator: adams_bashforth_mfix
    time_step: {rule: mfix}          # MFIX's step, 1/50 of the pair's collision time: coarse
    tolerances:
      rebound_angle_deg: 0.6           # 0.41 (contact point, LSD 12.5 deg); centre 0.12
      spin_over_speed: 7.5e-3          # 5.0e-3 (LSD 12.5 deg)
      tangential_restitution: 4.0e-2   # 2.8e-2 (Hertz 2.5 deg)
      normal_restitution: 4.0e-4       # 2.4e-4 (LSD 1.5 deg)
      energy_relative: 1.5e-3          # 7.0e-4
  wall_z:
    normal: [0.0, 0.0, 1.0]          # a floor: the same impact on another wall orientation
    tolerances:
      rebound_angle_deg: 1.0e-2
      spin_over_speed: 1.5e-4
      tangential_restitution: 1.5e-3
      normal_restitution: 1.0e-7
      energy_relative: 3.0e-6
sweep:
  label: "{law}.theta_{theta}"
  law: [lsd, hertz]
  theta: [0, 0.5, 1, 1.5, 2, 2.5, 5, 7.5, 10, 12.5, 15, 17.5, 20, 22.5, 25, 27.5, 30, 32.5, 35,
          37.5, 40, 42.5, 45, 47.5, 50, 52.5, 55, 57.5, 60, 62.5, 65]
study:
  - variant: default
    point: lsd.theta_10
    max_fraction: 0.05
    min_fraction: 1.0e-3
    count: 12
    fit_below: 0.02
    expected_order: {symplectic_euler: 2.0, velocity_verlet: 2.0, adams_bashforth_mfix: 1.0}
    order_tolerance: 0.3
    why: >-
      Stick and micro-slip (LSD, 10 degrees). Velocity Verlet is second order; symplectic Euler
      gives the same positions as velocity Verlet when the forces depend on positions and the
      history only and the run starts free of force (leapfrog), and the same velocities once
      the contact is over, so it is second order here too (measured 2.11 for both). MFIX's
      Adams-Bashforth measured 1.00: first order, its error 40x velocity Verlet's at t_c/1000.
      The orders are fitted to the worst error over four phases of first touch in the step.
  - variant: wall_z
    point: hertz.theta_50
    max_fraction: 0.02
    min_fraction: 5.0e-4
    count: 12
    fit_below: 0.02
    expected_order: {symplectic_euler: 2.5, velocity_verlet: 2.5, adams_bashforth_mfix: 2.5}
    order_tolerance: 0.5
    why: >-
      Sliding throughout (Hertz, 50 degrees): the tangential force is mu times the elastic
      normal force, so only the normal contact and the lever's overlap carry an error. All
      three are at least second order here (measured 2.62, 2.62, 2.86; the fit's band [2, 3]).
      The linear law is not studied in this range: its force's slope jumps at first touch and
      at separation, so its error swings by 100x with where they fall in the step.

# DEM04, a sphere slipping then rolling on a rough floor (MFIX verification manual). Read by
# dem04.cpp through the harness's CaseConfig; tolerances are explained in README.md beside this
# file.
name: DEM04
requirement: >-
  A sphere set sliding without spin on a rough floor shall decelerate and spin up as the closed
  form with the contact's lever r - delta/2 says at every step of the sliding phase, stop
  slipping at its slip time and then roll at its rolling speed (5/7 u0 to the lever's delta/2)
  within the sticking oscillation's bound, on a floor of any orientation, and on a belt (set down
  at rest on a floor whose surface moves) the same relative to the belt; and, run as MFIX runs
  it, reproduce MFIX's published slip times and rolling speeds.
source: >-
  MFIX verification manual, chapter 4, DEM04 (ball slipping on a rough surface), and MFiX 21.3's
  deck tests/dem/DEM04; closed form: doc/physics.md section 10 (verification/analytic/slip_roll.hpp)
scene: verification/cases/dem04_slip_roll/scene.yaml
settings:
  end_time: 0.02           # s, MFIX's TSTOP
  gravity: 9.81            # m/s^2, along the scene's -y (the floor's -normal)
  start: resting           # resting overlap m g / k_n (README); touching: zero overlap, as MFIX
  floor: at_rest           # belt: the floor's surface moves at -u0 under the sphere set down at
                           # rest, the same run seen from the belt (README, "On a belt")
# Shared by the variants that start at the resting overlap (default, symplectic_euler, tilted and
# the two on a belt); each limit: the worst of the first three variants' 27 runs, then the margin
# (README, "Tolerances"); the belt's runs measured against them in README, "On a belt".
tolerances:
  # Constant forces while sliding: every scheme is exact up to rounding (measured 9.7e-12 m/s
  # and 4.8e-8 rad/s on the tilted floor, 1.1e-13 and 3.9e-10 on the level one; margin 5).
  sliding_velocity_m_s: 5.0e-11
  sliding_spin_rad_s: 2.5e-7
  # t_s located linearly between the two steps around the zero (measured 1.5e-8, margin 3).
  slip_time_relative: 5.0e-8
  # u and a w at t_s, interpolated the same way (measured 3.7e-13; margin 5).
  rolling_velocity_relative: 2.0e-12
  # The closed form's own difference 5/7 - 2.5 q^2 / (1 + 2.5 q^2), q = 1 - delta / (2 r):
  # 2.097e-6 (analytic), limit 5 % above it.
  lever_vs_five_sevenths_relative: 2.2e-6
  # After t_s the undamped spring swings with at most the energy it held at the Coulomb limit:
  # |u - u_roll| <= mu g / omega_t, |slip| <= mu g (1 + 2.5 q^2) / omega_t (measured 0.9999 and
  # 1.0000 of the bounds, which the oscillation reaches; limit 1 % above).
  rolling_in_sticking_amplitudes: 1.01
# MFIX's nine runs (runtests.sh): MEW = MEW_W = 0.2 ... 1.0.
sweep:
  label: mu{mu:.1f}
  mu: [0.2, 0.3, 0.4, 0.5, 0.6, 0.7, 0.8, 0.9, 1.0]
variants:
  default:
    integrator: velocity_verlet
    time_step: {fraction_of_collision_time: 1.0e-2}
  symplectic_euler:
    integrator: symplectic_euler
    time_step: {fraction_of_collision_time: 1.0e-2}
  tilted:
    integrator: velocity_verlet
    time_step: {fraction_of_collision_time: 1.0e-2}
    floor_normal: [1.0, -2.0, 2.0]
  # A conveyor: the sphere set down at rest on a belt running at -u0; every check is of the
  # motion relative to the belt, which must be the default's and the tilted one's (the shared
  # tolerances hold them: README, "On a belt").
  belt:
    integrator: velocity_verlet
    time_step: {fraction_of_collision_time: 1.0e-2}
    floor: belt
  belt_tilted:
    integrator: velocity_verlet
    time_step: {fraction_of_collision_time: 1.0e-2}
    floor_normal: [1.0, -2.0, 2.0]
    floor: belt
  mfix_adams_bashforth:
    integrator: adams_bashforth_mfix
    time_step: {rule: mfix}
    gravity: 9.80665
    start: touching
    mfix_tables: {scheme: ADAMS_BASHFORTH,
                  times: data/mfix-reference/DEM04_AUTOTEST_POST_TIME.dat,
                  velocities: data/mfix-reference/DEM04_AUTOTEST_POST_TVEL.dat}
    tolerances:
      # Started touching, the normal force m g (1 - cos(omega_n t)) shifts the friction impulse
      # by at most mu m g / omega_n: |u - u_exact| <= mu g / omega_n (2.24e-4 m/s at mu = 1),
      # |w - w_exact| <= 2.5 mu g a / (r^2 omega_n) (1.12 rad/s); measured 2.248e-4 and 1.124,
      # a little above them from AB2's energy growth; limit about 11 % above.
      sliding_velocity_m_s: 2.5e-4
      sliding_spin_rad_s: 1.25
      # and t_s by at most 1 / omega_n (measured 0.93 of it at mu = 0.7): the bound itself.
      slip_time_shift_times_omega_n: 1.0
      # u - a w = 0 at t_s fixes u = u_roll whatever the impulse (measured 5.3e-7: the lever's
      # delta oscillates about its mean; margin 2).
      rolling_velocity_relative: 1.0e-6
      lever_vs_five_sevenths_relative: 2.2e-6
      # The normal oscillation keeps driving the sticking one (measured 1.94; margin 1.13).
      rolling_in_sticking_amplitudes: 2.2
      # MFIX's own slip times in the same bound (measured 0.89 of it at mu = 0.7).
      mfix_slip_time_shift_times_omega_n: 1.0
      # vdem's figures at the first step past zero slip against MFIX's, printed to 8 decimals:
      # measured 4.8e-9 (t_s mu g / u0) and 1.35e-8 (u / u0): limits one and two printed units.
      vs_mfix_time: 1.0e-8
      vs_mfix_velocity: 2.0e-8
study:
  point: mu0.4
  max_fraction: 0.03
  min_fraction: 5.0e-4
  count: 10
  fit_below: 0.005
  expected_order: {symplectic_euler: 2.0, velocity_verlet: 2.0, adams_bashforth_mfix: 1.0}
  order_tolerance: 0.3
  why: >-
    Every scheme is exact while the sphere slides (constant forces), so the error is the
    sticking oscillation's after t_s: its phase error, second order for symplectic Euler and
    velocity Verlet (both symplectic on the oscillator). MFIX's Adams-Bashforth is first order
    here: its error is an O(1) fraction of the oscillation's amplitude at MFIX's step and
    halves with the step (README). event_rk4 is not studied here yet: it carries the
    history since issue 13, but its continuous law sticks for t* = mu m g / (k_t u0) at first
    touch, an offset from this closed form that does not shrink with the step
    (tests/test_friction.cpp, EventRk4Friction.SlipThenRoll...).

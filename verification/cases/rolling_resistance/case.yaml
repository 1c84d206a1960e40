# ROLLING, rolling resistance on a plane (Ai, Chen, Rotter and Ooi 2011, models A and C): a sphere
# spinning in place, rolling on a level floor, rolling down an incline and held at rest on one.
# Read by rolling.cpp; README.md beside this file says where every limit comes from.
name: ROLLING
requirement: >-
  A sphere on a plane with rolling resistance mu_r shall, at every step: spinning in place without
  tangential friction, lose spin at 5/2 mu_r g / r; rolling without slip on a level floor,
  decelerate at mu_r r g l / (0.4 r^2 + l^2) (5/7 mu_r g for l = r); rolling on an incline of
  angle theta with tan(theta) > mu_r, accelerate at g (l sin - mu_r r cos) l / (0.4 r^2 + l^2)
  (5/7 g (sin - mu_r cos) for l = r); each within the tangential spring's and the rolling
  spring's derived transients; and where mu_r >= tan(theta) stay at rest within the springs'
  static deflections, the elastic-plastic spring-dashpot (model C) settling and the constant
  torque (model A) chattering by about one step's kick of its torque; on planes of several
  orientations.
source: >-
  Ai, Chen, Rotter and Ooi 2011 (Powder Technol. 206:269), models A (constant directional torque)
  and C (elastic-plastic spring-dashpot); closed forms: doc/physics.md sections 10 and 12
  (verification/analytic/slip_roll.hpp)
settings:
  sphere: {radius: 0.0025, density: 2500.0}   # glass, as tests/test_friction.cpp's Rolling.*
  gravity: 9.81             # m/s^2, along -up
  up: [0.0, 0.0, 1.0]       # the level floor's normal; an incline tilts it by theta
  k_n: 1.0e5                # N/m: the normal period 2 pi sqrt(m / k_n) is 2.54e-4 s
  e_n: 0.5                  # the normal dashpot (eta_n), which the tangential one scales
  tangential: {k_t_ratio: 0.2857142857142857, damping: 0.5}  # k_t = 2/7 k_n, eta_t = eta_n / 2
  time_step: 1.0e-6         # s: 1/254 of the normal period
  spin_speed: 10.0          # rad/s, the spinning sphere's w0
  roll_speed: 0.3           # m/s, the rolling sphere's u0 (w0 = u0 / l)
  integrator: velocity_verlet
tolerances:
  # Round-off of a closed form stepped 2e4 to 5e4 times: |w| ~ 10 rad/s and |u| ~ 1 m/s each
  # rounded per step (2e-15 x 2e4 x 10 = 4e-10; measured: README).
  spin_rad_s: 1.0e-9
  velocity_m_s: 1.0e-10
  # Each transient bound (the tangential spring's a / omega_t, the EPSD spring's lag
  # M tau / 2, the springs' static deflections x 2) is the limit times this (README).
  transient_bounds: 1.0
  # At rest: model C's spin over the last 20 % of the run, as a fraction of model A's kick
  # M dt / I (measured: README).
  epsd_late_spin_in_kicks: 1.0e-6
  # Model A's spin chatters by about M dt / I: its largest |w| over the last 20 % of the run
  # lies between these multiples of it (README).
  chatter_kicks_min: 0.5
  chatter_kicks_max: 2.0
variants:
  default: {}
  oblique:
    up: [1.0, -2.0, 2.0]    # the same planes turned: gravity along -(1, -2, 2) / 3
  gravity_x:
    up: [-1.0, 0.0, 0.0]    # gravity along +x
  event_rk4:
    integrator: event_rk4   # EPSD's spring carried in the stages, its cap's switches located;
                            # model A's torque as it is at each stage (README)
points:
  - {label: spin.constant_torque, motion: spin, law: constant_torque, mu_r: 0.05, end: 0.016}
  - {label: spin.epsd, motion: spin, law: epsd, mu_r: 0.05, end: 0.016}
  - {label: roll.constant_torque, motion: roll, law: constant_torque, mu: 0.5, mu_r: 0.05,
     end: 0.02}
  - {label: roll.epsd, motion: roll, law: epsd, mu: 0.5, mu_r: 0.05, end: 0.02}
  - {label: incline.constant_torque, motion: incline, law: constant_torque, theta: 10.0, mu: 0.5,
     mu_r: 0.1, end: 0.02}
  - {label: incline.epsd, motion: incline, law: epsd, theta: 10.0, mu: 0.5, mu_r: 0.1,
     end: 0.02}
  - {label: rest.constant_torque, motion: rest, law: constant_torque, theta: 10.0, mu: 0.5,
     mu_r: 0.2645, end: 0.05}
  - {label: rest.epsd, motion: rest, law: epsd, theta: 10.0, mu: 0.5, mu_r: 0.2645,
     epsd_damping: 0.3, end: 0.05}

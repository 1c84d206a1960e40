# Chung and Ooi 2011, test 7: two equal spheres approaching head-on at 0.2 m/s each, spinning
# in opposite senses (w2 = -w1) so that their surfaces do not move against each other at the
# contact point: there must be no friction at all. Run by the shared oblique shape
# (verification/cases/oblique/). Tolerances are explained in README.md beside this file.
name: CHUNG_OOI_7
requirement: >-
  Two equal spheres of radius 0.1 m meeting head-on at 0.2 m/s each and spinning at +w0 and -w0
  (0.175 to 21 rad/s) about a common axis normal to the line of centres (aluminium alloy and
  copper, mu = 0.4, e = 0.5) have no relative surface velocity at the contact point: the
  tangential force shall be zero to round-off throughout, the spins and the tangential velocity
  unchanged to round-off, and the normal rebound that of the fine integration.
source: >-
  Chung and Ooi 2011 (Granular Matter 13:643), test 7; doc/physics.md sections 9, 10 and 13
shape: oblique
settings:
  partner: sphere
  partner_sphere: {radius_ratio: 1.0, density_ratio: 1.0, spin: opposite}
  sphere: {radius: 0.1}
  materials:              # Chung and Ooi's test 7
    al_alloy: {density: 2700.0, youngs_modulus: 7.0e10, poisson_ratio: 0.33}
    copper: {density: 8900.0, youngs_modulus: 1.2e11, poisson_ratio: 0.35}
  normal_speed: 0.4       # m/s, the approach speed of the centres: 0.2 m/s each
  friction: 0.4
  restitution: 0.5
  normal: [0.2, 0.9, -0.3]
  integrator: velocity_verlet
  steps_per_contact: 1000
  reference_steps_per_scale: 400
tolerances:
  # velocity Verlet at t_c / 1000; worst measured over the 8 points in brackets (README)
  reference_convergence: 1.0e-8   # (2.8e-11)
  psi2: 1.0e-11                   # (1.8e-13: round-off; axis variant 0)
  omega: 1.0e-11                  # (9.8e-14)
  rebound_angle_deg: 1.0e-9       # (6.2e-12)
  centre_angle_deg: 1.0e-9        # (1.3e-11)
  normal_restitution: 2.0e-4      # (9.6e-5: velocity Verlet with the e = 0.5 dashpot)
  energy_relative: 2.0e-4         # (9.6e-5)
  no_friction: 1.0e-11            # round-off (7.5e-13 worst, the spin change; README)
variants:
  default:
    no_friction_check: round_off   # a generic line of centres: zero to round-off
  axis:
    normal: [1.0, 0.0, 0.0]        # the line of centres along x: every tangential term exactly 0
    no_friction_check: exact
sweep:
  label: "{material}.w0_{w0}"
  material: [al_alloy, copper]
  w0: [0.175, 1, 5, 21]

# THORNTON, the oblique impact of Thornton, Cummins and Cleary (2011): an elastic sphere on a
# rigid wall at 5 m/s and 1 to 45 degrees. Read by thornton.cpp; README.md beside this file says
# where every limit comes from.
name: THORNTON
requirement: >-
  A sphere striking a rigid wall at 5 m/s and 1 to 45 degrees from the normal with Coulomb
  friction (mu = 0.1) shall rebound with the normalised rebound slip psi2 and spin Omega, the
  rebound angles and the tangential restitution of an independent fine integration of the same
  contact (linear spring-dashpot with a Cundall-Strack spring, or Hertz with Mindlin's no-slip
  stiffness) within the integrator's error at its step, in the stick and micro-slip range and in
  the sliding range alike; where it slides throughout, with rigid-body impact theory
  (psi2 = psi1 - 7 and Omega = 5 to the lever's delta/2); and at 5 degrees its tangential force
  against the tangential displacement shall follow the integration's loop at every step.
source: >-
  Thornton, Cummins and Cleary 2011 (Powder Technol. 210:189) for the impact and its normalised
  variables, after Maw, Barber and Fawcett 1976 (Wear 38:101); Cundall and Strack 1979; Mindlin
  1949; doc/physics.md sections 9, 10 and 11
settings:
  sphere: {radius: 0.025, density: 2650.0, speed: 5.0, youngs_modulus: 7.0e10,
           poisson_ratio: 0.3}
  # The wall is rigid (infinite modulus). The linear law's k_n gives Hertz's elastic contact
  # time at 5 m/s head on (computed, README); k_t / k_n = 2 (1 - nu) / (2 - nu) = 0.8235.
  normal: [0.2, 0.9, -0.3]        # the wall's inward normal: any direction
  friction: 0.1
  e_n: 1.0                        # no dashpots
  integrator: velocity_verlet
  time_step: {steps_per_contact: 1000}  # dt = (contact time at 5 m/s head on) / this
  reference_steps_per_scale: 400  # the fine integration's largest step (and half of it)
  loop_angle: 5.0                 # deg: the point whose F_t(xi) loop is compared step by step
  loop_table_samples: 100        # rows of the loop in the table, for tools/plots/thornton_loop.py
tolerances:
  # The fine integration's change from N to 2N steps per scale (measured: README).
  reference_convergence: 1.0e-9
  # Round-off: sliding throughout, the Coulomb bound's impulse is the normal impulse exactly.
  rigid_tangential_over_speed: 1.0e-12
  # The loop, step by step: |F_t - F_t,ref(t)| within this many times the largest change of the
  # reference's F_t over one step (max |dF_t/dt| dt), and the displacement within this many
  # times the largest slip over one step (max |v_s| dt): the simulated contact may switch between
  # stick and slip up to a step away from the exact time (README, "The loop").
  loop_force_in_step_changes: 1.0
  loop_displacement_in_step_changes: 1.0
variants:
  default:
    tolerances:  # velocity Verlet at t_c / 1000; worst measured over the 20 points (README)
      psi2: 2.5e-3                     # 1.15e-3
      omega: 2.0e-3                    # 8.2e-4
      rebound_angle_deg: 1.0e-2        # 6.6e-3 (contact point); centre 1.9e-3
      spin_over_speed: 1.5e-4          # r w' / v: 8.2e-5
      tangential_restitution: 1.0e-3   # v_t' / v_t: 4.4e-4
      normal_restitution: 1.0e-7       # 3.0e-8
      energy_relative: 3.0e-6          # E'/E - 1 against the integration's: 1.4e-6
  damped:
    e_n: 0.5                      # Thornton et al.'s inelastic case: LSD and Hertz dashpots
    tolerances:  # first order with a dashpot (halving the step halves them): measured x ~2
      psi2: 2.0e-2                     # 9.9e-3
      omega: 1.5e-2                    # 7.1e-3
      rebound_angle_deg: 0.15          # 8.7e-2 (contact point); centre 2.9e-2
      spin_over_speed: 1.0e-3          # 4.3e-4
      tangential_restitution: 1.0e-3   # 3.0e-4
      normal_restitution: 7.5e-4       # 3.6e-4
      energy_relative: 7.5e-4          # 3.6e-4
      # The elastic part's discrete impulse is m (v_n + v_n') to first order only here.
      rigid_tangential_over_speed: 3.0e-4  # 1.5e-4
  wall_z:
    normal: [0.0, 0.0, 1.0]       # a floor: the same impact on another wall orientation
    tolerances:
      psi2: 2.5e-3
      omega: 2.0e-3
      rebound_angle_deg: 1.0e-2
      spin_over_speed: 1.5e-4
      tangential_restitution: 1.0e-3
      normal_restitution: 1.0e-7
      energy_relative: 3.0e-6
sweep:
  label: "{law}.theta_{theta}"
  law: [linear, hertz]
  theta: [1, 5, 10, 15, 20, 25, 30, 35, 40, 45]

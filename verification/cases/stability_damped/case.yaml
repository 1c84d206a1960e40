# Near-critical damping (doc/physics.md section 4). Read by stability_damped.cpp.
name: STAB_DAMPED
requirement: >-
  With e_n = 0.01 and 0.001, DEM02's particle shall run without NaN or energy gain and come to
  rest at the static overlap m g / k_n, and the time-step rule shall stay finite and within each
  integrator's stable limit although the damped collision time grows.
source: doc/physics.md section 4 (a rule on the damped t_c stops protecting the run as e_n -> 0)
scene: data/scenes/dem02.yaml
settings:
  k_n: 5.0e5
  fraction_of_collision_time: 0.02     # of the undamped half-period, like MFIX's /50
  end_time: 3.0
tolerances:
  # max rise of the mechanical energy above its value at release, / E0 (measured: 5.8e-4,
  # symplectic Euler's half-step lag of positions behind velocities)
  energy_rise_relative: 2.0e-3
  rest_overlap_relative: 1.0e-9    # |final overlap - m g / k_n| / (m g / k_n)
  rest_speed: 1.0e-9               # m/s, final speed
points:
  - {label: symplectic_euler.en0.01, integrator: symplectic_euler, e_n: 0.01}
  - {label: velocity_verlet.en0.01, integrator: velocity_verlet, e_n: 0.01}
  - {label: adams_bashforth_mfix.en0.01, integrator: adams_bashforth_mfix, e_n: 0.01}
  - {label: symplectic_euler.en0.001, integrator: symplectic_euler, e_n: 0.001}
  - {label: velocity_verlet.en0.001, integrator: velocity_verlet, e_n: 0.001}
  - {label: adams_bashforth_mfix.en0.001, integrator: adams_bashforth_mfix, e_n: 0.001}

# FREE_FALL: a particle under gravity alone, against x0 + v0 t + g t^2/2, for every integrator.
# Read by free_fall.cpp; the worked example of doc/adding-a-case.md. Tolerances: README.md.
name: FREE_FALL
requirement: >-
  A sphere under gravity alone shall follow x0 + v0 t + g t^2/2 and v0 + g t at every sample
  time, with each integrator's own known error and nothing more: none for velocity Verlet, MFIX's
  Adams-Bashforth and event RK4, and g t dt / 2 in position for symplectic Euler; to round-off.
source: >-
  Uniformly accelerated motion; the schemes' update rules as doc/physics.md section 3 gives them
  (the free flight of the MFIX verification manual's DEM01, without its wall contact)
scene: verification/cases/free_fall/scene.yaml
settings:
  sample_every: 0.1   # s, from t = 0 to the scene's end_time (1 s): 11 samples, every 100 steps
  # Position error after n steps of dt, in units of g t dt (t = n dt), from the update rules
  # (doc/physics.md section 3): symplectic Euler's x(n+1) = x(n) + dt v(n+1) with exact
  # velocities sums dt^2 g (1 + ... + n) = g t^2/2 + g t dt/2; velocity Verlet's drift
  # dt v + dt^2 g/2, Adams-Bashforth's trapezoid on a linear v and RK4 on a quadratic are exact.
  position_error_coefficient:
    symplectic_euler: 0.5
    velocity_verlet: 0.0
    adams_bashforth_mfix: 0.0
    event_rk4: 0.0
tolerances:
  # Round-off only: 1000 steps each rounding a coordinate of at most 3 m (eps 3 m = 6.7e-16 m)
  # accumulate at most 6.7e-13 m; 1e-11 m leaves room and is 5e5 times below symplectic Euler's
  # g t dt / 2 = 4.9e-3 m at t = 1 s, so a scheme with another error than its own fails.
  position_m: 1.0e-11
  # Velocities of at most 10 m/s over 1000 steps: at most 2.2e-12 m/s of round-off.
  velocity_m_s: 1.0e-11
sweep:
  label: "{integrator}"
  integrator: [symplectic_euler, velocity_verlet, adams_bashforth_mfix, event_rk4]

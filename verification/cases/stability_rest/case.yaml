# Long rest: a particle, and columns of several, on the floor for 1e6 steps. Read by
# stability_rest.cpp.
name: STAB_REST
requirement: >-
  A particle, and a column of 3 or 5, released touching on the floor, shall settle to the
  analytic static overlaps (each contact carrying the weight above it) within 1e-9 of them and
  then, over 1e6 steps, neither drift nor jitter.
source: doc/physics.md section 4; statics of a column of identical spheres
scene: data/scenes/dem02.yaml
settings:
  k_n: 5.0e5
  e_n: 0.5
  steps: 1000000
  fraction_of_collision_time: 0.02
tolerances:
  overlap_relative: 1.0e-9   # |overlap - k m g / k_n| / (k m g / k_n), every contact
  drift_m: 1.0e-12           # max - min of each centre height over the last tenth of the run
  jitter_m_s: 1.0e-12        # largest speed over the last tenth of the run
points:
  - {label: velocity_verlet.n1, integrator: velocity_verlet, particles: 1}
  - {label: velocity_verlet.n3, integrator: velocity_verlet, particles: 3}
  - {label: velocity_verlet.n5, integrator: velocity_verlet, particles: 5}
  - {label: symplectic_euler.n5, integrator: symplectic_euler, particles: 5}
  - {label: adams_bashforth_mfix.n5, integrator: adams_bashforth_mfix, particles: 5}

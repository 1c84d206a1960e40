# Stiff contacts and steps around each integrator's stability limit (doc/physics.md section 4).
# Read by stability_stiff.cpp.
name: STAB_STIFF
requirement: >-
  For k_n from 5e4 to 5e9 N/m at a fixed step, and at 0.9 and 1.3 times each integrator's stable
  limit of omega0 dt, a run below the limit shall stay bounded (no apex above the release
  height), and a run above it shall be refused before it starts by a message naming the limit
  and the step needed, and, when run anyway, stop with an instability error.
source: doc/physics.md section 4; framework/scene/stability.cpp for the limits
scene: data/scenes/dem02.yaml
settings:
  e_n: 0.9
  fixed_step: 5.0e-5   # s, for the k_n sweep
  end_time: 4.0
  bounces: 3           # apexes recorded in the k_n sweep
  # Near the limit: the particle starts pressed to this many static overlaps and oscillates on
  # the spring for this many contact durations (pi / omega0).
  start_overlap_over_static: 1.5
  contact_durations: 2000
tolerances:
  apex_over_h0: 1.0   # bounded: every apex <= h0 (e_n < 1 only ever loses energy)
  # Below the limit, near it: |z_end - z_static| / static overlap at most the starting offset
  # (start_overlap_over_static - 1): the oscillation has not grown.
  offset_over_static_overlap: 0.5
points:
  - {label: symplectic_euler.kn5e4, integrator: symplectic_euler, k_n: 5.0e4}
  - {label: symplectic_euler.kn5e6, integrator: symplectic_euler, k_n: 5.0e6}
  - {label: symplectic_euler.kn5e8, integrator: symplectic_euler, k_n: 5.0e8}
  - {label: symplectic_euler.kn5e9, integrator: symplectic_euler, k_n: 5.0e9}
  - {label: velocity_verlet.kn5e4, integrator: velocity_verlet, k_n: 5.0e4}
  - {label: velocity_verlet.kn5e6, integrator: velocity_verlet, k_n: 5.0e6}
  - {label: velocity_verlet.kn5e8, integrator: velocity_verlet, k_n: 5.0e8}
  - {label: velocity_verlet.kn5e9, integrator: velocity_verlet, k_n: 5.0e9}
  - {label: adams_bashforth_mfix.kn5e4, integrator: adams_bashforth_mfix, k_n: 5.0e4}
  - {label: adams_bashforth_mfix.kn5e6, integrator: adams_bashforth_mfix, k_n: 5.0e6}
  - {label: adams_bashforth_mfix.kn5e8, integrator: adams_bashforth_mfix, k_n: 5.0e8}
  - {label: adams_bashforth_mfix.kn5e9, integrator: adams_bashforth_mfix, k_n: 5.0e9}
  - {label: symplectic_euler.below, integrator: symplectic_euler, k_n: 5.0e6, of_limit: 0.9}
  - {label: symplectic_euler.above, integrator: symplectic_euler, k_n: 5.0e6, of_limit: 1.3}
  - {label: velocity_verlet.below, integrator: velocity_verlet, k_n: 5.0e6, of_limit: 0.9}
  - {label: velocity_verlet.above, integrator: velocity_verlet, k_n: 5.0e6, of_limit: 1.3}
  - {label: adams_bashforth_mfix.below, integrator: adams_bashforth_mfix, k_n: 5.0e6, of_limit: 0.9}
  - {label: adams_bashforth_mfix.above, integrator: adams_bashforth_mfix, k_n: 5.0e6, of_limit: 1.3}

# DEM02, the bouncing particle of the MFIX verification manual. Read by dem02.cpp through the
# harness's CaseConfig; tolerances are explained in README.md beside this file.
name: DEM02
requirement: >-
  The apex height of a smooth sphere after each of its first 10 bounces on a rigid floor shall
  match the exact solution of the same linear spring-dashpot model within 0.1 %, and its
  difference from the hard-sphere formula shall equal the exact model's and shrink as k_n grows.
source: MFIX verification manual, section 4.2 (DEM02, bouncing particle), figs. 4.5 and 4.6
scene: data/scenes/dem02.yaml
# 18 points, the first list outermost; {k_n} in the label is the value as written here.
sweep:
  label: kn{k_n}.en{e_n:.1f}
  k_n: [5e4, 5e5, 5e6]                  # N/m
  e_n: [0.5, 0.6, 0.7, 0.8, 0.9, 1.0]
# How the default variant runs; the other variants override what they change.
settings:
  integrator: velocity_verlet
  time_step: {fraction_of_collision_time: 5.0e-4}
  gravity: 9.81
  apex_rule: flight
  bounces: 10
  end_time: 10.0
  end_of_contact: pull      # the dashpot may pull at the end of contact, as in MFIX
tolerances:
  # |apex - exact soft-contact apex| and |% difference from hard sphere - exact model's|:
  # the issue's bound (README: velocity Verlet at t_c/2000 measures 0.037 %).
  error_vs_exact_percent: 0.1
variants:
  default:                  # the settings above
  clamp:
    # The force is clamped at zero (LIGGGHTS limitForce, LAMMPS limit_damping): the particle
    # leaves before the overlap closes, against the exact clamped solution (README).
    end_of_contact: clamp
  mesh_floor:
    # The floor a triangulated mesh read from an STL file: 128 triangles, the sphere landing on
    # the vertex at the floor's centre where eight of them meet (README).
    floor_mesh: data/meshes/dem02_floor.stl
  mfix:
    integrator: adams_bashforth_mfix
    time_step: {rule: mfix}
    gravity: 9.80665
    apex_rule: velocity_sign_change
    bounces: 50
    end_time: 10.0
    reference_table: data/mfix-reference/POST_HEIGHT.dat
    tolerances:
      vs_mfix_percent: 2.0e-5   # README: MFIX's table prints 8 decimals
# Work-precision studies (vdem study DEM02): every integrator over steps from t_c/10 to t_c/2000
# at one point of a variant; the observed order of the error against the exact solution is
# asserted (CTest DEM02.order.<integrator>, DEM02.clamp.order.<integrator>).
study:
  - variant: default
    point: kn5e5.en0.9
    max_fraction: 0.1
    min_fraction: 5.0e-4
    count: 30
    fit_below: 0.02           # fit the order where the error is asymptotic
    expected_order: {symplectic_euler: 1.0, velocity_verlet: 1.0, adams_bashforth_mfix: 1.0,
                     event_rk4: 4.0}
    order_tolerance: 0.3
    why: >-
      The force switches on with a jump (the dashpot term at the first instant of overlap), and
      none of these schemes locates the onset inside its step, so each loses a first-order amount
      at every impact whatever its order on smooth problems (doc/physics.md section 3; Tuley et
      al. 2010, Comput. Chem. Eng. 34:886). event_rk4 locates each contact's start and end inside
      the step and integrates the frozen, smooth contact with RK4, so it keeps RK4's fourth order
      (free flight is exact).
  - variant: clamp
    point: kn5e5.en0.9
    max_fraction: 0.1
    min_fraction: 5.0e-4
    count: 30
    fit_below: 0.02
    expected_order: {symplectic_euler: 1.0, velocity_verlet: 1.0, adams_bashforth_mfix: 1.0,
                     event_rk4: 4.0}
    order_tolerance: 0.3
    why: >-
      The same point and steps with the force clamped at zero: the particle leaves when k delta +
      eta delta' reaches zero, before the overlap closes, where the force is continuous but its
      slope jumps. The onset keeps its jump, so the classic schemes stay first order. event_rk4
      locates the clamp instant as an event besides each contact's start and end and integrates
      the smooth pieces between them with RK4, so it keeps fourth order; without that event it
      measured second order here (README), which fails this verdict.

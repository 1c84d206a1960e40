# DEM03, two stacked particles compressed between two walls (MFIX verification manual).
# Read by dem03.cpp; tolerances are explained in README.md beside this file.
name: DEM03
requirement: >-
  Two spheres stacked and compressed between a floor and a ceiling shall follow the independent
  fine (RK4) solution of their two coupled equations of motion to within 1e-4 of a diameter at
  every sample over 1 ms, and, run as MFIX runs it, reproduce MFIX's published positions.
source: >-
  MFIX verification manual, section 4.3 (DEM03, two stacked compressed particles);
  doc/physics.md section 6
settings:
  # d = 1 mm; bottom particle 2e4 kg/m^3, top 1e4 kg/m^3; walls 1.8 mm apart; k_n = 1e3 N/m for
  # all contacts; released at rest, each contact overlapping (0.05, 0.1, 0.05 mm).
  setup: {diameter: 1.0e-3, density_bottom: 2.0e4, density_top: 1.0e4, ceiling: 1.8e-3,
          k_n: 1.0e3, z_bottom: 0.45e-3, z_top: 1.35e-3, gravity: 9.81, end_time: 1.0e-3}
variants:
  default:
    integrator: velocity_verlet
    fraction_of_collision_time: 1.0e-3
    sample_every: 1.0e-5       # s
    tolerances:
      # max |z - z_RK4| / d over both particles and samples; measured 1.5e-5 with damping
      # (velocity Verlet's first-order damping error), a margin of 6.
      error_over_diameter: 1.0e-4
  mfix:
    integrator: adams_bashforth_mfix   # at MFIX's TCOLL/50 step, sampled at MFIX's output times
    reference_tables: [data/mfix-reference/DEM03_AUTOTEST_POST_POS1.dat,
                       data/mfix-reference/DEM03_AUTOTEST_POST_POS2.dat]
    tolerances:
      vs_mfix_m: 1.0e-8        # max |z - z_MFIX|: MFIX prints positions to 1e-8 m
points:
  - {label: en1.0, e_n: 1.0}
  - {label: en0.9, e_n: 0.9}
  - {label: en0.8, e_n: 0.8}
  - {label: en0.7, e_n: 0.7}
  - {label: en0.6, e_n: 0.6}
  - {label: en0.5, e_n: 0.5}

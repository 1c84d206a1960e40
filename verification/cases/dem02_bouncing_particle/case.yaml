# DEM02, the bouncing particle of the MFIX verification manual. Read by dem02.cpp; tolerances are
# explained in README.md beside this file.
name: DEM02
requirement: >-
  The apex height of a smooth sphere after each of its first 10 bounces on a rigid floor shall
  match the exact solution of the same linear spring-dashpot model within 0.1 %, and its
  difference from the hard-sphere formula shall equal the exact model's and shrink as k_n grows.
source: MFIX verification manual, section 4.2 (DEM02, bouncing particle), figs. 4.5 and 4.6
scene: data/scenes/dem02.yaml
sweep:
  k_n: [5.0e4, 5.0e5, 5.0e6]            # N/m
  e_n: [0.5, 0.6, 0.7, 0.8, 0.9, 1.0]
variants:
  default:
    integrator: velocity_verlet
    time_step: {fraction_of_collision_time: 5.0e-4}
    gravity: 9.81
    apex_rule: flight
    bounces: 10
    end_time: 10.0
    tolerances:
      error_vs_exact_percent: 0.1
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

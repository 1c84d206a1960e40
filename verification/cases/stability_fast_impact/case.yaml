# Fast impacts: a particle that travels a large part of its radius in one step. Read by
# stability_fast_impact.cpp.
name: STAB_FAST
requirement: >-
  A particle striking the floor so fast that it travels more than 0.2 of its radius in one step
  shall be refused before the run, and, run anyway, either rebound without its centre ever
  crossing the floor or stop with an error that says so: never pass silently through a wall.
source: >-
  doc/physics.md section 4; LIGGGHTS documentation, fix check/timestep/gran (it warns when a
  particle travels more than the neighbour skin in one step)
scene: data/scenes/dem02.yaml
settings:
  step: 1.0e-5          # s
  omega0_dt: 0.5        # the wall contact's stiffness, set so that the contact itself is resolvable
  e_n: 0.9
tolerances:
  refuse_above_travel: 0.2   # radii per step (framework/scene/stability.hpp kMaxTravelPerStep)
points:
  - {label: travel0.05, travel_per_step: 0.05}
  - {label: travel0.15, travel_per_step: 0.15}
  - {label: travel0.3, travel_per_step: 0.3}
  - {label: travel0.6, travel_per_step: 0.6}
  - {label: travel1.2, travel_per_step: 1.2}
  - {label: travel3.0, travel_per_step: 3.0}

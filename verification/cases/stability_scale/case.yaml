# Scale: the same dimensionless set-up at d = 10 um and d = 1 m. Read by stability_scale.cpp.
name: STAB_SCALE
requirement: >-
  A bouncing sphere with d = 10 um and with d = 1 m, in the same dimensionless set-up (h0 = 2.5 d,
  k_n = K m g / d, the same e_n and step fraction), shall give the same dimensionless apex heights
  h / d and bounce times t / sqrt(d / g) within 1e-9.
source: dimensional analysis of the linear spring-dashpot bounce (doc/physics.md sections 1 and 2)
scene: data/scenes/dem02.yaml
settings:
  diameters: {small: 1.0e-5, large: 1.0}   # m
  stiffness_number: 2.0e4   # K = k_n d / (m g): the static overlap is d / K
  release_height_over_d: 2.5
  fraction_of_collision_time: 1.0e-3
  end_time_over_sqrt_d_over_g: 20.0
  bounces: 5
tolerances:
  # h/d and t/sqrt(d/g) of the two runs: they differ only by rounding, while a unit slip or an
  # absolute tolerance hidden in the code would show at order one.
  relative_difference: 1.0e-9
points:
  - {label: en0.5, e_n: 0.5}
  - {label: en0.9, e_n: 0.9}

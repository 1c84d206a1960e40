# Scale: the same dimensionless set-up at d = 10 um and d = 1 m. Read by stability_scale.cpp.
name: STAB_SCALE
requirement: >-
  A bouncing sphere with d = 10 um and with d = 1 m, in the same dimensionless set-up (h0 = 2.5 d,
  k_n = K m g / d, the same e_n and step fraction), shall give the same dimensionless apex heights
  h / d and bounce times t / sqrt(d / g) within 1e-9.
source: dimensional analysis of the LSD bounce (references.md section 2)
stiffness_number: 2.0e4   # K = k_n d / (m g): the static overlap is d / K
bounces: 5
tolerances:
  relative_difference: 1.0e-9
points:
  - {label: en0.5, e_n: 0.5}
  - {label: en0.9, e_n: 0.9}

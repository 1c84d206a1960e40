# e_n = 1 for 1000 bounces (doc/physics.md sections 3 and 4). Read by stability_elastic.cpp;
# tolerances explained in README.md beside this file.
name: STAB_ELASTIC
requirement: >-
  With e_n = 1, DEM02's particle shall keep its apex within 1 % of the release height over 1000
  bounces under the symplectic schemes, with no drift above 1 %, and MFIX's Adams-Bashforth shall
  gain energy at the rate its own amplification predicts, within a factor 2.
source: >-
  doc/physics.md section 4 (MFIX's Adams-Bashforth gains energy without damping); the MFIX
  verification manual's DEM02 set-up as MFiX 21.3's test deck runs it (tests/dem/DEM02)
scene: data/scenes/dem02.yaml
settings:
  bounces: 1000
  step: mfix   # MFIX's particle-particle TCOLL/50, as MFIX runs DEM02
tolerances:
  symplectic_apex_relative: 1.0e-2   # max |h_k - h0| / h0 over all bounces (measured <= 2.9e-3)
  symplectic_drift: 1.0e-2           # |least-squares drift of h - r| over all bounces (<= 3.3e-3)
  growth_ratio_factor: 2.0           # measured / predicted growth per bounce within [1/2, 2]
sweep:
  label: "{integrator}.kn{k_n}"
  k_n: [5e4, 5e6]                    # N/m
  integrator: [symplectic_euler, velocity_verlet, adams_bashforth_mfix]

# e_n = 1 for 1000 bounces (references.md sections 1 and 4). Read by stability_elastic.cpp;
# tolerances explained in README.md beside this file.
name: STAB_ELASTIC
requirement: >-
  With e_n = 1, DEM02's particle shall keep its apex within 1 % of the release height over 1000
  bounces under the symplectic schemes, with no drift above 1 %, and MFIX's Adams-Bashforth shall gain energy at the rate
  its own amplification predicts, within a factor 2.
source: references.md sections 1 and 4 (MFIX's AB2 apex creep); MFIX DEM02 set-up
bounces: 1000
step: mfix   # MFIX's particle-particle TCOLL/50, as MFIX runs DEM02
tolerances:
  symplectic_apex_relative: 1.0e-2   # max |h_k - h0| / h0 over all bounces
  symplectic_drift: 1.0e-2           # |least-squares drift of h - r| over all bounces
  growth_ratio_factor: 2.0           # measured / predicted growth per bounce within [1/2, 2]
points:
  - {label: symplectic_euler.kn5e4, integrator: symplectic_euler, k_n: 5.0e4}
  - {label: velocity_verlet.kn5e4, integrator: velocity_verlet, k_n: 5.0e4}
  - {label: adams_bashforth_mfix.kn5e4, integrator: adams_bashforth_mfix, k_n: 5.0e4}
  - {label: symplectic_euler.kn5e6, integrator: symplectic_euler, k_n: 5.0e6}
  - {label: velocity_verlet.kn5e6, integrator: velocity_verlet, k_n: 5.0e6}
  - {label: adams_bashforth_mfix.kn5e6, integrator: adams_bashforth_mfix, k_n: 5.0e6}

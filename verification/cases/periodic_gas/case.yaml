# PERIODIC_GAS: an elastic gas in a fully periodic box keeps its momentum to round-off and its
# energy within the bound of its integrator, its spheres crossing faces, edges and corners while
# in contact. Read by periodic_gas.cpp. Tolerances: README.md.
name: PERIODIC_GAS
requirement: >-
  An elastic gas in a box periodic along x, y and z shall keep its total momentum to round-off
  and its mechanical energy (kinetic + the springs' stored energy) within the integrator's
  bounded energy error for linear springs, for every search, with contacts acting through the
  faces.
source: >-
  Newton's third law pair by pair (momentum); the modified energy of symplectic schemes for a
  harmonic oscillator (Hairer, Lubich and Wanner, Geometric Numerical Integration, 2nd ed.,
  2006, sections I.1 and IX.8): the energy error of velocity Verlet stays within (omega dt)^2/4
  of the energy, symplectic Euler's within omega dt/2, omega = pi / t_c; the minimum-image
  convention (Allen and Tildesley, Computer Simulation of Liquids, 2nd ed., 2017, section 1.6)
scene: verification/cases/periodic_gas/scene.yaml
settings:
  speed: 1.0          # m/s, each velocity component uniform in [-speed, speed]
  velocity_seed: 11
  sample_every: 0.002 # s
  # The bound on |E(t) - E(0)| / E(0), in units of (omega dt)^2 / 4 for velocity Verlet and of
  # omega dt / 2 for symplectic Euler: 1 is the oscillator's amplitude with all the energy in
  # one spring.
  energy_bound_order:
    velocity_verlet: 2
    symplectic_euler: 1
tolerances:
  # |P(t) - P(0)| / sum m |v|: the pair forces cancel exactly; each step rounds every m v, some
  # 1.1e-16 of it, and 1e4 steps of random-signed rounding add about 1e-14.
  momentum_relative: 1.0e-12
  # The fraction of the oscillator's bound the gas may reach: at most 1 (a single spring holding
  # all the energy); the gas keeps a few % of its energy in springs at a time.
  energy_fraction_of_bound: 1.0
  # At least half the spheres cross a face, and contacts act through faces.
  min_crossing_fraction: 0.5
sweep:
  label: "{integrator}.{search}"
  integrator: [velocity_verlet, symplectic_euler]
  search: [all_pairs, cell_list, verlet_list]

#pragma once
// MFIX DEM03's reference: two spheres stacked on a floor under a ceiling, compressed, along one
// vertical line. The two coupled equations of motion with linear spring-dashpot contacts
// (floor-1, 1-2, 2-ceiling) integrated by classic RK4 at a tiny step: an independent solution,
// sharing no code with the framework's contact loops or integrators.
#include <utility>
#include <vector>

namespace vdem::analytic {

struct StackedParticles {
  double radius;       // both, m
  double mass1, mass2; // bottom, top, kg
  double ceiling;      // height of the upper wall (the floor is at 0), m
  double k_n;          // N/m, all three contacts
  double e_n;          // all three contacts; dashpots from it with each contact's m*
  double g;            // m/s^2, downwards
  double z1, z2;       // initial centre heights, at rest
};

// Centre heights (z1, z2) at each of the given times (ascending), by RK4 with `steps_per_unit`
// steps per 1/omega0 of the stiffest contact (landing exactly on each requested time).
std::vector<std::pair<double, double>> stacked_particles_rk4(const StackedParticles& s,
                                                             const std::vector<double>& times,
                                                             double steps_per_unit = 2000.0);

} // namespace vdem::analytic

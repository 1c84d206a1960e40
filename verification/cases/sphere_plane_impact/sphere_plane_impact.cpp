// SPHERE_PLANE: a sphere striking a rigid plane without gravity. See README.md beside this file.
#include "impact/impact_case.hpp"

namespace vdem::verification {

std::unique_ptr<Case> make_case_sphere_plane_impact(CaseConfig config) {
  return make_impact_case(std::move(config), ImpactPartner::RigidPlane);
}

} // namespace vdem::verification

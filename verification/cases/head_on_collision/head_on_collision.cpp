// HEADON: two identical spheres meeting head-on without gravity. See README.md beside this file.
#include "impact/impact_case.hpp"

namespace vdem::verification {

std::unique_ptr<Case> make_case_head_on_collision(CaseConfig config) {
  return make_impact_case(std::move(config), ImpactPartner::IdenticalSphere);
}

} // namespace vdem::verification

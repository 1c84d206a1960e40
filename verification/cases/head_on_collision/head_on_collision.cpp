// HEADON: two identical spheres meeting head-on without gravity. See README.md beside this file.
#include "head_on_collision.hpp"

#include "impact/impact_case.hpp"

#include <filesystem>

namespace vdem::verification {

std::unique_ptr<Case> make_head_on_collision_case(const std::string& data_root) {
  return make_impact_case(
      (std::filesystem::path(data_root) / "verification/cases/head_on_collision/case.yaml")
          .string(),
      ImpactPartner::IdenticalSphere);
}

} // namespace vdem::verification

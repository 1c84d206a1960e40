// SPHERE_PLANE: a sphere striking a rigid plane without gravity. See README.md beside this file.
#include "sphere_plane_impact.hpp"

#include "impact/impact_case.hpp"

#include <filesystem>

namespace vdem::verification {

std::unique_ptr<Case> make_sphere_plane_impact_case(const std::string& data_root) {
  return make_impact_case(
      (std::filesystem::path(data_root) / "verification/cases/sphere_plane_impact/case.yaml")
          .string(),
      ImpactPartner::RigidPlane);
}

} // namespace vdem::verification

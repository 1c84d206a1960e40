#pragma once
// The shared machinery of the impact cases (HEADON, SPHERE_PLANE): each case folder holds its
// case.yaml and a factory (make_case_<folder>) that names its partner.
#include "harness/case_config.hpp"

#include <memory>
#include <string>

namespace vdem::verification {

enum class ImpactPartner { IdenticalSphere, RigidPlane };

std::unique_ptr<Case> make_impact_case(CaseConfig config, ImpactPartner partner);

} // namespace vdem::verification

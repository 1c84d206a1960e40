#pragma once
// The impact shape, shared by HEADON and SPHERE_PLANE: a case folder holding only its case.yaml
// (`shape: impact`, settings.partner) and README; make_case_shape_impact builds it.
#include "harness/case_config.hpp"

#include <memory>
#include <string>

namespace vdem::verification {

enum class ImpactPartner { IdenticalSphere, RigidPlane };

std::unique_ptr<Case> make_impact_case(CaseConfig config, ImpactPartner partner);
std::unique_ptr<Case> make_case_shape_impact(CaseConfig config);

} // namespace vdem::verification

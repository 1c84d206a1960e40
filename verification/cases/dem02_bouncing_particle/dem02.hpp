#pragma once
#include "harness/case.hpp"

#include <memory>
#include <string>

namespace vdem::verification {

// Reads verification/cases/dem02_bouncing_particle/case.yaml under data_root.
std::unique_ptr<Case> make_dem02_case(const std::string& data_root);

} // namespace vdem::verification

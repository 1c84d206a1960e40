#pragma once
#include "harness/case.hpp"

#include <memory>
#include <string>

namespace vdem::verification {

std::unique_ptr<Case> make_stability_fast_impact_case(const std::string& data_root);

} // namespace vdem::verification

#pragma once
// The frame of a stability case: a ConfiguredCase (its YAML through CaseConfig) labelled
// `stability` as well as `verification`; each case implements prepare().
#include "harness/case_config.hpp"

#include <string>
#include <vector>

namespace vdem::verification {

class StabilityCase : public ConfiguredCase {
public:
  using ConfiguredCase::ConfiguredCase;
  std::vector<std::string> labels() const override { return {"stability", "verification"}; }
};

} // namespace vdem::verification

#pragma once
// The frame of a stability case: its YAML (name, requirement, source, tolerances, points) and
// labels; each case implements run().
#include "harness/case_config.hpp"

#include <filesystem>
#include <fmt/format.h>
#include <string>

namespace vdem::verification {

class StabilityCase : public Case {
public:
  StabilityCase(std::string root, const std::string& folder,
                std::initializer_list<const char*> extra)
      : root_(std::move(root)),
        c_(read_case_config(
            (std::filesystem::path(root_) / "verification/cases" / folder / "case.yaml").string(),
            extra)) {}
  std::string name() const override { return c_.name; }
  std::string requirement() const override { return c_.requirement; }
  std::string source() const override { return c_.source; }
  std::string tolerances() const override {
    std::string t;
    for (const auto& [k, v] : c_.tolerances)
      t += fmt::format("{}{} = {}", t.empty() ? "" : "; ", k, v);
    return t + " (README.md beside case.yaml)";
  }
  std::vector<std::string> labels() const override { return {"stability", "verification"}; }
  std::vector<Point> points(const std::string&) const override { return c_.points; }

protected:
  std::string root_;
  CaseConfig c_;
};

} // namespace vdem::verification

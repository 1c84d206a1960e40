#pragma once
// An explicit registry of cases: cases are added by a plain function call listed in
// cases/all_cases.cpp, not by static initialisers (which a static library can silently drop).
#include "harness/case.hpp"

#include <memory>
#include <string>
#include <vector>

namespace vdem::verification {

class Registry {
public:
  // Throws std::invalid_argument on a duplicate name.
  void add(std::unique_ptr<Case> c);
  const Case* find(const std::string& name) const;
  const std::vector<std::unique_ptr<Case>>& cases() const { return cases_; }

private:
  std::vector<std::unique_ptr<Case>> cases_;
};

// Every case of the project. data_root is the folder that holds data/ and verification/.
Registry make_registry(const std::string& data_root);

} // namespace vdem::verification

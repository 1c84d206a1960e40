#include "harness/registry.hpp"

#include <stdexcept>

namespace vdem::verification {

void Registry::add(std::unique_ptr<Case> c) {
  if (!c)
    throw std::invalid_argument("Registry::add: null case");
  if (find(c->name()))
    throw std::invalid_argument("Registry::add: duplicate case name '" + c->name() + "'");
  cases_.push_back(std::move(c));
}

const Case* Registry::find(const std::string& name) const {
  for (const auto& c : cases_)
    if (c->name() == name)
      return c.get();
  return nullptr;
}

} // namespace vdem::verification

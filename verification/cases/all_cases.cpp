// The list of every verification case. A new case adds one line here (doc/adding-a-case.md).
#include "dem02_bouncing_particle/dem02.hpp"
#include "harness/registry.hpp"

namespace vdem::verification {

Registry make_registry(const std::string& data_root) {
  Registry r;
  r.add(make_dem02_case(data_root));
  return r;
}

} // namespace vdem::verification

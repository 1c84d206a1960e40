#pragma once
// The two ways a run can be refused or stopped, known to every layer: bad input (exit 2) and a
// run that went unstable (exit 3). Both carry one line that says what is wrong.
#include <fmt/format.h>

#include <stdexcept>
#include <string>

namespace vdem {

// A problem in an input file: names the file, the key path ("contact.k_n", "particles[2].radius")
// and what is wrong, with the line where it is known.
class InputError : public std::runtime_error {
public:
  InputError(const std::string& file, const std::string& key, const std::string& problem,
             int line = -1)
      : std::runtime_error(line >= 0 ? fmt::format("{}:{}: {}: {}", file, line + 1, key, problem)
                                     : fmt::format("{}: {}: {}", file, key, problem)),
        key_(key) {}
  const std::string& key() const { return key_; }

private:
  std::string key_;
};

// A run that stopped because it stopped being physical (non-finite state, energy growth, a
// particle through a wall, a particle moving too far in one step).
class InstabilityError : public std::runtime_error {
public:
  using std::runtime_error::runtime_error;
};

} // namespace vdem

#pragma once
// Where the vdem program finds its data: the folder holding data/ (scenes, reference tables)
// and verification/cases/ (each case's case.yaml and README).
#include <stdexcept>
#include <string>

namespace vdem {

// The data folder was not where the lookup said it should be; what() names where it looked.
struct DataRootError : std::runtime_error {
  using std::runtime_error::runtime_error;
};

// The first of, in this order (an override that does not hold the data is an error, it is not
// skipped):
//   1. `option`, the --data-root value, when not empty;
//   2. the environment variable VDEM_DATA_ROOT, when set and not empty;
//   3. <folder of the running executable>/../share/vdem: PREFIX/share/vdem beside an installed
//      PREFIX/bin/vdem, and build/share/vdem beside build/apps/vdem in the build tree, where
//      configure links data/ and verification/ to the source tree.
// Returns an absolute path (symbolic links kept).
std::string find_data_root(const std::string& option);

// The running executable's absolute path (/proc/self/exe), empty if it cannot be read.
std::string executable_path();

} // namespace vdem

#include "data_root.hpp"

#include <fmt/format.h>

#include <cstdlib>
#include <filesystem>
#include <system_error>

namespace vdem {

namespace fs = std::filesystem;

namespace {

bool holds_data(const fs::path& root) {
  std::error_code ec;
  return fs::is_directory(root / "data", ec) && fs::is_directory(root / "verification/cases", ec);
}

std::string checked(const fs::path& root, const std::string& how) {
  const fs::path abs = fs::absolute(root).lexically_normal();
  if (!holds_data(abs))
    throw DataRootError(fmt::format("vdem's data folder was not found: {} does not hold data/ "
                                    "and verification/cases/ ({})",
                                    abs.string(), how));
  return abs.string();
}

} // namespace

std::string executable_path() {
  std::error_code ec;
  const fs::path exe = fs::read_symlink("/proc/self/exe", ec);
  return ec ? std::string() : exe.string();
}

std::string find_data_root(const std::string& option) {
  if (!option.empty())
    return checked(option, "given by --data-root");
  if (const char* env = std::getenv("VDEM_DATA_ROOT"); env && *env)
    return checked(env, "given by the environment variable VDEM_DATA_ROOT");
  const std::string exe = executable_path();
  if (exe.empty())
    throw DataRootError("vdem's data folder was not found: the program's own path "
                        "(/proc/self/exe) cannot be read; give --data-root or set VDEM_DATA_ROOT");
  const fs::path root = fs::path(exe).parent_path() / ".." / "share" / "vdem";
  return checked(root, fmt::format("looked beside the program {}; give --data-root DIR or set "
                                   "VDEM_DATA_ROOT",
                                   exe));
}

} // namespace vdem

#include "fuzz_common.hpp"

#include <yaml-cpp/yaml.h>

#include <cstdlib>
#include <fstream>
#include <stdexcept>
#include <system_error>
#include <unistd.h>

namespace vdem::fuzz {

namespace {

struct WorkDir {
  std::filesystem::path path;
  WorkDir() {
    const char* tmp = std::getenv("TMPDIR");
    std::string pattern = std::string(tmp && *tmp ? tmp : "/tmp") + "/vdem-fuzz-XXXXXX";
    if (!mkdtemp(pattern.data()))
      throw std::runtime_error("fuzz: cannot create a folder from " + pattern);
    path = pattern;
  }
  ~WorkDir() {
    std::error_code ec;
    std::filesystem::remove_all(path, ec);
  }
};

} // namespace

const std::filesystem::path& work_dir() {
  static const WorkDir dir;
  return dir.path;
}

std::filesystem::path write_input(const std::string& name, std::string_view bytes) {
  const std::filesystem::path p = work_dir() / name;
  std::ofstream out(p, std::ios::binary | std::ios::trunc);
  out.write(bytes.data(), static_cast<std::streamsize>(bytes.size()));
  if (!out)
    throw std::runtime_error("fuzz: cannot write " + p.string());
  return p;
}

bool names_file_outside(std::string_view scene_text) {
  YAML::Node root;
  try {
    root = YAML::Load(std::string(scene_text));
  } catch (const YAML::Exception&) {
    return false; // the loader refuses it before reading any particle file
  }
  // The loader reads a particle file only from particles: {file: ...} (io/scene_yaml.cpp).
  if (!root.IsMap() || !root["particles"] || !root["particles"].IsMap())
    return false;
  const YAML::Node file = root["particles"]["file"];
  if (!file || !file.IsScalar())
    return false;
  const std::filesystem::path p(file.Scalar());
  if (p.is_absolute())
    return true;
  for (const auto& part : p)
    if (part == "..")
      return true;
  return false;
}

} // namespace vdem::fuzz

#include "io/yaml_reader.hpp"

#include <fstream>
#include <sstream>

namespace vdem {

YAML::Node load_yaml_file(const std::string& path) {
  std::ifstream in(path);
  if (!in)
    throw InputError(path, "(file)", "cannot be opened for reading");
  std::stringstream buf;
  buf << in.rdbuf();
  YAML::Node root;
  try {
    root = YAML::Load(buf.str());
  } catch (const YAML::ParserException& e) {
    throw InputError(path, "(syntax)", e.msg, e.mark.line);
  }
  if (!root.IsDefined() || root.IsNull())
    throw InputError(path, "(document)", "the file is empty");
  return root;
}

} // namespace vdem

#pragma once
// The common part of a case's YAML file: name, requirement, source, tolerances and an explicit
// list of parameter points. A case reads its own extra keys from `root`.
#include "harness/case.hpp"
#include "io/yaml_reader.hpp"

#include <map>
#include <string>
#include <vector>

namespace vdem::verification {

struct CaseConfig {
  std::string file;
  std::string name, requirement, source;
  std::map<std::string, double> tolerances;
  std::vector<Point> points;
  YAML::Node root;

  double tolerance(const std::string& key) const;
};

// Reads `name`, `requirement`, `source`, `tolerances` (a map of numbers) and `points` (a list of
// maps with a `label` and numbers or strings). Throws InputError naming the file and key.
// `extra_keys` are the other top-level keys the case allows.
CaseConfig read_case_config(const std::string& path, std::initializer_list<const char*> extra_keys);

} // namespace vdem::verification

#include "harness/case_config.hpp"

#include <fmt/format.h>

namespace vdem::verification {

double CaseConfig::tolerance(const std::string& key) const {
  const auto it = tolerances.find(key);
  if (it == tolerances.end())
    throw InputError(file, "tolerances." + key, "missing required key");
  return it->second;
}

CaseConfig read_case_config(const std::string& path,
                            std::initializer_list<const char*> extra_keys) {
  CaseConfig c;
  c.file = path;
  c.root = load_yaml_file(path);
  const YamlReader r(path);
  r.require_map(c.root, "");
  for (const auto& kv : c.root) {
    const auto key = kv.first.as<std::string>();
    bool known = key == "name" || key == "requirement" || key == "source" || key == "tolerances" ||
                 key == "points";
    for (const char* k : extra_keys)
      known = known || key == k;
    if (!known)
      r.fail(key, "unknown key", kv.first);
  }
  c.name = r.text(r.child(c.root, "", "name"), "name");
  c.requirement = r.text(r.child(c.root, "", "requirement"), "requirement");
  c.source = r.text(r.child(c.root, "", "source"), "source");
  const YAML::Node tol = r.child(c.root, "", "tolerances");
  r.require_map(tol, "tolerances");
  for (const auto& kv : tol) {
    const auto k = kv.first.as<std::string>();
    c.tolerances[k] = positive(r, kv.second, "tolerances." + k);
  }
  const YAML::Node pts = r.child(c.root, "", "points");
  if (!pts.IsSequence() || pts.size() == 0)
    r.fail("points", "must be a non-empty list of {label, ...}", pts);
  for (std::size_t i = 0; i < pts.size(); ++i) {
    const std::string key = fmt::format("points[{}]", i);
    r.require_map(pts[i], key);
    Point p;
    p.label = r.text(r.child(pts[i], key, "label"), key + ".label");
    for (const auto& kv : pts[i]) {
      const auto k = kv.first.as<std::string>();
      if (k == "label")
        continue;
      double v = 0;
      if (kv.second.IsScalar() && YAML::convert<double>::decode(kv.second, v))
        p.values[k] = v;
      else
        p.options[k] = r.text(kv.second, key + "." + k);
    }
    c.points.push_back(p);
  }
  return c;
}

} // namespace vdem::verification

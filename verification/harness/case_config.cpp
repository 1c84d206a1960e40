#include "harness/case_config.hpp"

#include <fmt/format.h>

#include <regex>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <set>

namespace vdem::verification {

// ---- KeyLog and Point -------------------------------------------------------------------------

std::vector<std::pair<std::string, int>> KeyLog::unread() const {
  const std::lock_guard lock(mutex_);
  std::vector<std::pair<std::string, int>> out;
  for (const auto& [key, line] : declared_)
    if (!read_.count(key))
      out.emplace_back(key, line);
  return out;
}

void KeyLog::require_all_read() const {
  const auto keys = unread();
  if (keys.empty())
    return;
  std::string others;
  if (keys.size() > 1)
    others = fmt::format(" ({} more unread: {}{})", keys.size() - 1, keys[1].first,
                         keys.size() > 2 ? ", ..." : "");
  throw InputError(file_, keys.front().first, "never read by the case" + others,
                   keys.front().second);
}

namespace {

std::string point_key(const Point& p, const std::string& name) {
  return p.origin.empty() ? name : p.origin + "." + name;
}

[[noreturn]] void missing_point_key(const Point& p, const std::string& name) {
  throw InputError(p.log ? p.log->file() : std::string("(case)"), point_key(p, name),
                   fmt::format("missing required key (point '{}')", p.label));
}

} // namespace

double Point::value(const std::string& name) const {
  const auto it = values.find(name);
  if (it == values.end())
    missing_point_key(*this, name);
  if (log)
    log->mark(point_key(*this, name));
  return it->second;
}

const std::string& Point::option(const std::string& name) const {
  const auto it = options.find(name);
  if (it == options.end())
    missing_point_key(*this, name);
  if (log)
    log->mark(point_key(*this, name));
  return it->second;
}

// ---- Checks -----------------------------------------------------------------------------------
// Each comparison is written so that a NaN on either side makes it false.

Check at_most(std::string what, double measured, double limit, std::string note) {
  return {std::move(what), measured, limit, "<=", measured <= limit, std::move(note)};
}

Check at_least(std::string what, double measured, double limit, std::string note) {
  return {std::move(what), measured, limit, ">=", measured >= limit, std::move(note)};
}

Check below(std::string what, double measured, double limit, std::string note) {
  return {std::move(what), measured, limit, "<", measured < limit, std::move(note)};
}

Check within(std::string what, double measured, double reference, double tolerance,
             std::string note) {
  const double d = std::abs(measured - reference);
  return {std::move(what), d, tolerance, "<=", d <= tolerance, std::move(note)};
}

Check is_true(std::string what, bool fact, std::string note) {
  return {std::move(what), fact ? 1.0 : 0.0, 1.0, "==", fact, std::move(note)};
}

// ---- CaseConfig -------------------------------------------------------------------------------

namespace {

int line_of(const YAML::Node& n) {
  return n.IsDefined() ? n.Mark().line : -1;
}

// Declares every leaf (scalar or list) under `n` as `prefix.key...` and stores it.
void flatten(const YamlReader& r, const YAML::Node& n, const std::string& prefix,
             std::map<std::string, YAML::Node>& leaves, KeyLog& log) {
  if (n.IsMap()) {
    r.require_map(n, prefix); // each key once
    for (const auto& kv : n)
      flatten(r, kv.second, prefix + "." + kv.first.as<std::string>(), leaves, log);
    return;
  }
  if (n.IsNull())
    r.fail(prefix, "has no value", n);
  leaves[prefix] = n;
  log.declare(prefix, line_of(n));
}

void read_tolerances(const YamlReader& r, const YAML::Node& n, const std::string& prefix,
                     std::map<std::string, YAML::Node>& leaves, KeyLog& log) {
  r.require_map(n, prefix);
  for (const auto& kv : n) {
    const std::string key = prefix + "." + kv.first.as<std::string>();
    (void)vdem::positive(r, kv.second, key);
    leaves[key] = kv.second;
    log.declare(key, line_of(kv.first));
  }
}

// A scalar as a number if it reads as one.
bool as_number(const YAML::Node& n, double& v) {
  return n.IsScalar() && YAML::convert<double>::decode(n, v);
}

// "kn{k_n}.en{e_n:.1f}": {name} is the value as written in case.yaml, {name:spec} a number
// formatted with that fmt spec.
std::string format_label(const YamlReader& r, const std::string& format,
                         const std::vector<std::pair<std::string, YAML::Node>>& at,
                         const YAML::Node& where) {
  std::string out;
  for (std::size_t i = 0; i < format.size(); ++i) {
    if (format[i] != '{') {
      out += format[i];
      continue;
    }
    const std::size_t close = format.find('}', i);
    if (close == std::string::npos)
      r.fail("sweep.label", "unclosed '{'", where);
    const std::string field = format.substr(i + 1, close - i - 1);
    const std::size_t colon = field.find(':');
    const std::string name = field.substr(0, colon);
    const auto it =
        std::find_if(at.begin(), at.end(), [&](const auto& p) { return p.first == name; });
    if (it == at.end())
      r.fail("sweep.label", fmt::format("'{{{}}}' names no swept key", name), where);
    if (colon == std::string::npos) {
      out += it->second.Scalar();
    } else {
      double v = 0;
      if (!as_number(it->second, v))
        r.fail("sweep.label", fmt::format("'{{{}}}': a format spec needs a number", field), where);
      try {
        out += fmt::format(fmt::runtime("{:" + field.substr(colon + 1) + "}"), v);
      } catch (const fmt::format_error& e) {
        r.fail("sweep.label", fmt::format("'{{{}}}': {}", field, e.what()), where);
      }
    }
    i = close;
  }
  return out;
}

Point make_point(std::string label, const std::vector<std::pair<std::string, YAML::Node>>& kv,
                 std::string origin, std::shared_ptr<KeyLog> log) {
  Point p;
  p.label = std::move(label);
  p.origin = std::move(origin);
  p.log = std::move(log);
  for (const auto& [k, node] : kv) {
    double v = 0;
    if (as_number(node, v))
      p.values[k] = v;
    else
      p.options[k] = node.Scalar();
  }
  return p;
}

// One study's map; `at` is where it is in the file ("study", or "study[1]" in a list).
StudySpec read_study(const YamlReader& r, const YAML::Node& st, const std::string& at) {
  r.allow_keys(st, at,
               {"variant", "point", "max_fraction", "min_fraction", "count", "fit_below",
                "expected_order", "order_tolerance", "why"});
  const auto key = [&](const char* name) { return at + "." + name; };
  StudySpec s;
  if (const YAML::Node v = st["variant"])
    s.variant = r.text(v, key("variant"));
  s.point = r.text(r.child(st, at, "point"), key("point"));
  s.max_fraction = vdem::positive(r, r.child(st, at, "max_fraction"), key("max_fraction"));
  s.min_fraction = vdem::positive(r, r.child(st, at, "min_fraction"), key("min_fraction"));
  s.count = static_cast<int>(r.integer(r.child(st, at, "count"), key("count")));
  if (s.count < 2)
    r.fail(key("count"), "must be >= 2", st["count"]);
  s.fit_below = vdem::positive(r, r.child(st, at, "fit_below"), key("fit_below"));
  s.order_tolerance = vdem::positive(r, r.child(st, at, "order_tolerance"), key("order_tolerance"));
  s.why = r.text(r.child(st, at, "why"), key("why"));
  const YAML::Node eo = r.child(st, at, "expected_order");
  r.require_map(eo, key("expected_order"));
  for (const auto& kv : eo) {
    const auto name = kv.first.as<std::string>();
    if (!integrator_from_string(name))
      r.fail(key("expected_order") + "." + name, "unknown integrator", kv.first);
    s.expected_order[name] = vdem::positive(r, kv.second, key("expected_order") + "." + name);
  }
  return s;
}

} // namespace

CaseConfig CaseConfig::load(const std::string& data_root, const std::string& folder) {
  return load_file(
      data_root,
      (std::filesystem::path(data_root) / "verification/cases" / folder / "case.yaml").string());
}

CaseConfig CaseConfig::load_file(const std::string& data_root, const std::string& path) {
  CaseConfig c;
  c.data_root_ = data_root;
  c.log_ = std::make_shared<KeyLog>(path);
  KeyLog& log = *c.log_;
  const YAML::Node root = load_yaml_file(path);
  const YamlReader r(path);
  r.allow_keys(root, "",
               {"name", "requirement", "source", "shape", "scene", "settings", "tolerances",
                "points", "sweep", "variants", "study"});
  // Read by the harness itself.
  c.name_ = r.text(r.child(root, "", "name"), "name");
  c.requirement_ = r.text(r.child(root, "", "requirement"), "requirement");
  c.source_ = r.text(r.child(root, "", "source"), "source");
  // The build reads `shape` (which shared implementation runs a folder without C++); here it
  // is only checked to be a name.
  if (const YAML::Node s = root["shape"]) {
    const std::string shape = r.text(s, "shape");
    if (!std::regex_match(shape, std::regex("[a-z][a-z0-9_]*")))
      r.fail("shape", "must be the name of a shared case folder (lower case, digits, _)", s);
  }

  if (const YAML::Node s = root["scene"]) {
    c.scene_ = r.text(s, "scene");
    log.declare("scene", line_of(s));
  }
  if (const YAML::Node s = root["settings"]) {
    r.require_map(s, "settings");
    flatten(r, s, "settings", c.leaves_, log);
  }
  if (const YAML::Node t = root["tolerances"])
    read_tolerances(r, t, "tolerances", c.leaves_, log);

  if (const YAML::Node v = root["variants"]) {
    r.require_map(v, "variants");
    for (const auto& kv : v) {
      const auto name = kv.first.as<std::string>();
      const std::string prefix = "variants." + name;
      c.variants_.push_back(name);
      if (kv.second.IsNull())
        continue; // a variant with nothing of its own
      r.require_map(kv.second, prefix);
      for (const auto& item : kv.second) {
        const auto key = item.first.as<std::string>();
        if (key == "tolerances")
          read_tolerances(r, item.second, prefix + ".tolerances", c.leaves_, log);
        else
          flatten(r, item.second, prefix + "." + key, c.leaves_, log);
      }
    }
    if (c.variants_.empty() || c.variants_.front() != "default")
      r.fail("variants", "the first variant must be 'default'", v);
  } else {
    c.variants_ = {"default"};
  }

  const YAML::Node pts = root["points"], sweep = root["sweep"];
  if (pts.IsDefined() == sweep.IsDefined())
    r.fail(pts ? "sweep" : "points", "give either points: (a list) or sweep: (lists to combine)",
           pts ? sweep : root);
  if (pts) {
    if (!pts.IsSequence() || pts.size() == 0)
      r.fail("points", "must be a non-empty list of {label, ...}", pts);
    for (std::size_t i = 0; i < pts.size(); ++i) {
      const std::string key = fmt::format("points[{}]", i);
      r.require_map(pts[i], key);
      std::vector<std::pair<std::string, YAML::Node>> kv;
      for (const auto& item : pts[i]) {
        const auto k = item.first.as<std::string>();
        if (k == "label")
          continue;
        if (!item.second.IsScalar())
          r.fail(key + "." + k, "must be a number or a name", item.second);
        kv.emplace_back(k, item.second);
        log.declare(key + "." + k, line_of(item.first));
      }
      c.points_.push_back(
          make_point(r.text(r.child(pts[i], key, "label"), key + ".label"), kv, key, c.log_));
    }
  } else {
    r.require_map(sweep, "sweep");
    const std::string format = r.text(r.child(sweep, "sweep", "label"), "sweep.label");
    std::vector<std::pair<std::string, YAML::Node>> lists;
    for (const auto& item : sweep) {
      const auto k = item.first.as<std::string>();
      if (k == "label")
        continue;
      if (!item.second.IsSequence() || item.second.size() == 0)
        r.fail("sweep." + k, "must be a non-empty list", item.second);
      for (std::size_t i = 0; i < item.second.size(); ++i)
        if (!item.second[i].IsScalar())
          r.fail(fmt::format("sweep.{}[{}]", k, i), "must be a number or a name", item.second[i]);
      lists.emplace_back(k, item.second);
      log.declare("sweep." + k, line_of(item.first));
    }
    if (lists.empty())
      r.fail("sweep", "needs at least one list besides label", sweep);
    // The product is counted before any point is made: a few short lists can ask for more
    // points than memory holds, or than a 64-bit count (a double holds it, exactly up to 2^53).
    double count = 1.0;
    for (const auto& list : lists)
      count *= static_cast<double>(list.second.size());
    if (count > static_cast<double>(kMaxCasePoints))
      r.fail("sweep",
             fmt::format("{} points, more than the {} a case may have", count, kMaxCasePoints),
             sweep);
    // The cartesian product, the first list outermost.
    std::vector<std::size_t> index(lists.size(), 0);
    for (;;) {
      std::vector<std::pair<std::string, YAML::Node>> at;
      for (std::size_t j = 0; j < lists.size(); ++j)
        at.emplace_back(lists[j].first, lists[j].second[index[j]]);
      c.points_.push_back(
          make_point(format_label(r, format, at, sweep["label"]), at, "sweep", c.log_));
      std::size_t j = lists.size();
      while (j > 0 && ++index[j - 1] == lists[j - 1].second.size())
        index[--j] = 0;
      if (j == 0)
        break;
    }
  }
  std::set<std::string> labels;
  for (const Point& p : c.points_)
    if (!labels.insert(p.label).second)
      r.fail(pts ? "points" : "sweep.label", fmt::format("duplicate point label '{}'", p.label),
             pts ? pts : sweep);

  // One study (a map) or several (a list of maps), at most one per variant.
  if (const YAML::Node st = root["study"]) {
    const bool list = st.IsSequence();
    if (list && st.size() == 0)
      r.fail("study", "must be a study (a map) or a non-empty list of them", st);
    for (std::size_t i = 0; i < (list ? st.size() : 1); ++i) {
      const YAML::Node one = list ? st[i] : st;
      const std::string at = list ? fmt::format("study[{}]", i) : "study";
      StudySpec spec = read_study(r, one, at);
      if (std::find(c.variants_.begin(), c.variants_.end(), spec.variant) == c.variants_.end())
        r.fail(at + ".variant", fmt::format("no variant '{}'", spec.variant), one["variant"]);
      for (const StudySpec& other : c.studies_)
        if (other.variant == spec.variant)
          r.fail(at + ".variant",
                 fmt::format("a second study of variant '{}' (one per variant)", spec.variant),
                 one["variant"] ? one["variant"] : one);
      if (!labels.count(spec.point))
        r.fail(at + ".point", fmt::format("no point '{}'", spec.point), one["point"]);
      c.studies_.push_back(std::move(spec));
    }
    log.declare("study", line_of(st));
  }
  return c;
}

std::string CaseConfig::data_path(const std::string& relative) const {
  return (std::filesystem::path(data_root_) / relative).string();
}

std::string CaseConfig::scene() const {
  if (!scene_)
    throw InputError(file(), "scene", "missing required key");
  log_->mark("scene");
  return data_path(*scene_);
}

std::vector<StudySpec> CaseConfig::studies() const {
  if (!studies_.empty())
    log_->mark("study");
  return studies_;
}

std::optional<CaseConfig::Found> CaseConfig::find(const std::string& variant,
                                                  const std::string& key) const {
  for (const std::string& prefix : {"variants." + variant + ".", std::string("settings.")}) {
    const auto it = leaves_.find(prefix + key);
    if (it != leaves_.end()) {
      log_->mark(it->first);
      return Found{it->first, it->second};
    }
  }
  return std::nullopt;
}

CaseConfig::Found CaseConfig::get(const std::string& variant, const std::string& key) const {
  if (std::find(variants_.begin(), variants_.end(), variant) == variants_.end())
    throw std::invalid_argument(fmt::format("{}: no variant '{}'", file(), variant));
  if (auto f = find(variant, key))
    return *f;
  throw InputError(file(), "settings." + key,
                   fmt::format("missing required key (nor in variants.{})", variant));
}

bool CaseConfig::has(const std::string& variant, const std::string& key) const {
  for (const std::string& prefix : {"variants." + variant + ".", std::string("settings.")}) {
    const std::string full = prefix + key;
    const auto it = leaves_.lower_bound(full);
    if (it != leaves_.end() &&
        (it->first == full || it->first.compare(0, full.size() + 1, full + ".") == 0))
      return true;
  }
  return false;
}

double CaseConfig::number(const std::string& variant, const std::string& key) const {
  const Found f = get(variant, key);
  return YamlReader(file()).number(f.node, f.key);
}

double CaseConfig::positive(const std::string& variant, const std::string& key) const {
  const Found f = get(variant, key);
  return vdem::positive(YamlReader(file()), f.node, f.key);
}

double CaseConfig::restitution(const std::string& variant, const std::string& key) const {
  const Found f = get(variant, key);
  return vdem::restitution(YamlReader(file()), f.node, f.key);
}

long CaseConfig::integer(const std::string& variant, const std::string& key) const {
  const Found f = get(variant, key);
  return YamlReader(file()).integer(f.node, f.key);
}

std::string CaseConfig::text(const std::string& variant, const std::string& key) const {
  const Found f = get(variant, key);
  return YamlReader(file()).text(f.node, f.key);
}

std::vector<double> CaseConfig::numbers(const std::string& variant, const std::string& key) const {
  const Found f = get(variant, key);
  const YamlReader r(file());
  if (!f.node.IsSequence() || f.node.size() == 0)
    r.fail(f.key, "must be a non-empty list of numbers", f.node);
  std::vector<double> v;
  for (std::size_t i = 0; i < f.node.size(); ++i)
    v.push_back(r.number(f.node[i], fmt::format("{}[{}]", f.key, i)));
  return v;
}

std::vector<std::string> CaseConfig::texts(const std::string& variant,
                                           const std::string& key) const {
  const Found f = get(variant, key);
  const YamlReader r(file());
  if (!f.node.IsSequence() || f.node.size() == 0)
    r.fail(f.key, "must be a non-empty list of strings", f.node);
  std::vector<std::string> v;
  for (std::size_t i = 0; i < f.node.size(); ++i)
    v.push_back(r.text(f.node[i], fmt::format("{}[{}]", f.key, i)));
  return v;
}

IntegratorKind CaseConfig::integrator(const std::string& variant, const std::string& key) const {
  const Found f = get(variant, key);
  const YamlReader r(file());
  const std::string name = r.text(f.node, f.key);
  const auto kind = integrator_from_string(name);
  if (!kind)
    r.fail(f.key, fmt::format("unknown integrator '{}'", name), f.node);
  return *kind;
}

std::string CaseConfig::data_file(const std::string& variant, const std::string& key) const {
  return data_path(text(variant, key));
}

double CaseConfig::tolerance(const std::string& variant, const std::string& key) const {
  if (std::find(variants_.begin(), variants_.end(), variant) == variants_.end())
    throw std::invalid_argument(fmt::format("{}: no variant '{}'", file(), variant));
  for (const std::string& prefix :
       {"variants." + variant + ".tolerances.", std::string("tolerances.")}) {
    const auto it = leaves_.find(prefix + key);
    if (it != leaves_.end()) {
      log_->mark(it->first);
      return it->second.as<double>();
    }
  }
  throw InputError(file(), "tolerances." + key,
                   fmt::format("missing required key (nor in variants.{}.tolerances)", variant));
}

std::string CaseConfig::describe_tolerances() const {
  std::string out;
  for (const auto& [key, node] : leaves_) {
    const auto at = key.find("tolerances.");
    if (at == std::string::npos)
      continue;
    const std::string scope = at == 0 ? "" : key.substr(9, at - 10) + ": "; // "variants.X."
    out += fmt::format("{}{}{} = {}", out.empty() ? "" : "; ", scope,
                       key.substr(at + std::string("tolerances.").size()), node.Scalar());
  }
  return out.empty() ? "none" : out;
}

std::string CaseConfig::describe_tolerances(const std::string& variant) const {
  std::string out;
  const std::string own = "variants." + variant + ".tolerances.", shared = "tolerances.";
  for (const std::string& prefix : {own, shared})
    for (auto it = leaves_.lower_bound(prefix);
         it != leaves_.end() && it->first.compare(0, prefix.size(), prefix) == 0; ++it) {
      const std::string key = it->first.substr(prefix.size());
      if (prefix == shared && leaves_.count(own + key))
        continue; // overridden by the variant
      out += fmt::format("{}{} = {}", out.empty() ? "" : "; ", key, it->second.Scalar());
    }
  return out.empty() ? "none" : out;
}

// ---- The audit --------------------------------------------------------------------------------

void audit_case(const Case& c) {
  for (const std::string& v : c.variants())
    for (const Point& p : c.points(v))
      (void)c.prepare(p, v);
  (void)c.studies();
  c.check_keys_read();
}

} // namespace vdem::verification

#pragma once
// What every case's YAML file holds, read once by the harness (doc/adding-a-case.md has the
// schema): name, requirement, source, an optional scene, shared settings and tolerances, the
// points (an explicit list, or a sweep whose cartesian product gives them), named variants (maps
// of settings and tolerances that override the shared ones) and an optional work-precision study.
//
// Every leaf key is tracked: reading it through this class (or a Point's value()/option())
// marks it, and require_all_read() reports the first key nothing read as an InputError naming
// the file, the line and the key. audit_case() prepares every point of every variant and then
// calls it, so a limit written in case.yaml that the C++ ignores cannot go unnoticed.
#include "harness/case.hpp"
#include "io/yaml_reader.hpp"
#include "scene/scene.hpp"

#include <map>
#include <memory>
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

namespace vdem::verification {

// The most points a case may have (a sweep's cartesian product): every case of the project has
// fewer than 100, and `vdem verify` runs each point.
constexpr std::size_t kMaxCasePoints = 10000;

class CaseConfig {
public:
  // Reads data_root/verification/cases/<folder>/case.yaml.
  static CaseConfig load(const std::string& data_root, const std::string& folder);
  // Reads a case file at any path; relative data paths are resolved against data_root.
  static CaseConfig load_file(const std::string& data_root, const std::string& path);

  const std::string& file() const { return log_->file(); }
  const std::string& name() const { return name_; }
  const std::string& requirement() const { return requirement_; }
  const std::string& source() const { return source_; }
  // A path under the data root (the folder holding data/ and verification/).
  std::string data_path(const std::string& relative) const;
  const std::string& data_root() const { return data_root_; }

  // `scene:`, as a path under the data root (an InputError if absent).
  std::string scene() const;
  // Variant names in file order, the first "default"; {"default"} without a variants: block.
  const std::vector<std::string>& variants() const { return variants_; }
  // The points (the same for every variant), each tracking its values in this file's log.
  const std::vector<Point>& points() const { return points_; }
  // The study: block's studies (one, or a list, at most one per variant), in file order.
  std::vector<StudySpec> studies() const;

  // A setting of a variant: the variant's own value if it has one, else the shared
  // `settings:`; `key` may be a dotted path into a nested map ("sphere.radius"). Throws an
  // InputError naming variants.V.KEY if neither has it.
  bool has(const std::string& variant, const std::string& key) const;
  double number(const std::string& variant, const std::string& key) const;
  double positive(const std::string& variant, const std::string& key) const;
  double restitution(const std::string& variant, const std::string& key) const;
  long integer(const std::string& variant, const std::string& key) const;
  std::string text(const std::string& variant, const std::string& key) const;
  std::vector<double> numbers(const std::string& variant, const std::string& key) const;
  std::vector<std::string> texts(const std::string& variant, const std::string& key) const;
  IntegratorKind integrator(const std::string& variant, const std::string& key) const;
  // A data path setting, resolved under the data root.
  std::string data_file(const std::string& variant, const std::string& key) const;

  // A limit: the variant's `tolerances:` first, then the shared ones.
  double tolerance(const std::string& variant, const std::string& key) const;
  // Every tolerance and its value, for Case::tolerances(); does not count as reading them.
  std::string describe_tolerances() const;
  // The tolerances a variant sees: its own, then the shared ones it does not override.
  std::string describe_tolerances(const std::string& variant) const;

  const KeyLog& log() const { return *log_; }
  void require_all_read() const { log_->require_all_read(); }

private:
  struct Found {
    std::string key; // full path in the file
    YAML::Node node;
  };
  std::optional<Found> find(const std::string& variant, const std::string& key) const;
  Found get(const std::string& variant, const std::string& key) const;

  std::string data_root_;
  std::shared_ptr<KeyLog> log_;
  std::string name_, requirement_, source_;
  std::optional<std::string> scene_;
  std::vector<std::string> variants_;
  std::vector<Point> points_;
  std::vector<StudySpec> studies_;
  // Leaves by full path: "settings.k_n", "variants.mfix.gravity", "tolerances.x", ...
  std::map<std::string, YAML::Node> leaves_;
};

// A case whose name, requirement, source, tolerances, variants, points and study come from its
// CaseConfig; it implements prepare() (and study_run() if its YAML has a study: block).
class ConfiguredCase : public Case {
public:
  explicit ConfiguredCase(CaseConfig config) : c_(std::move(config)) {}
  std::string name() const override { return c_.name(); }
  std::string requirement() const override { return c_.requirement(); }
  std::string source() const override { return c_.source(); }
  std::string tolerances() const override {
    return c_.describe_tolerances() + " (where they come from: README.md beside case.yaml)";
  }
  std::string variant_tolerances(const std::string& variant) const override {
    return c_.describe_tolerances(variant) + " (where they come from: README.md beside case.yaml)";
  }
  std::vector<std::string> variants() const override { return c_.variants(); }
  std::vector<Point> points(const std::string&) const override { return c_.points(); }
  std::vector<StudySpec> studies() const override { return c_.studies(); }
  // A case whose YAML has a study: block overrides this.
  StudyRun study_run(const Point&, const std::string&, const std::string&, double) const override {
    throw std::logic_error(c_.file() + ": has a study: block, but " + c_.name() +
                           " implements no study_run");
  }
  void check_keys_read() const override { c_.require_all_read(); }

protected:
  CaseConfig c_;
};

// Prepares (without running) every point of every variant of the case, reads its study spec if
// it has one, and then throws the InputError of the first key of its YAML nothing read.
void audit_case(const Case& c);

} // namespace vdem::verification

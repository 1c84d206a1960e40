// DEM02, the bouncing particle (MFIX verification manual 4.2). See README.md beside this file.
#include "dem02.hpp"

#include "analytic/bounce.hpp"
#include "simulation/simulation.hpp"
#include "io/scene_yaml.hpp"
#include "io/yaml_reader.hpp"
#include "probes/apex_probe.hpp"

#include <fmt/format.h>

#include <chrono>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>

namespace vdem::verification {

namespace {

struct Variant {
  IntegratorKind integrator;
  TimeStepSpec time_step;
  double g;
  ApexProbe::Rule rule;
  int bounces;
  double end_time;
  std::map<std::string, double> tolerances;
  std::string reference_table; // MFIX's published table (mfix variant)
};

struct Config {
  std::string file;
  std::string name, requirement, source, scene;
  std::vector<double> k_n, e_n;
  std::vector<std::pair<std::string, Variant>> variants;
  StudySpec study;
};

std::vector<double> number_list(const YamlReader& r, const YAML::Node& n, const std::string& key) {
  if (!n.IsSequence() || n.size() == 0)
    r.fail(key, "must be a non-empty list of numbers", n);
  std::vector<double> v;
  for (std::size_t i = 0; i < n.size(); ++i)
    v.push_back(positive(r, n[i], fmt::format("{}[{}]", key, i)));
  return v;
}

Variant read_variant(const YamlReader& r, const YAML::Node& n, const std::string& key) {
  r.allow_keys(n, key,
               {"integrator", "time_step", "gravity", "apex_rule", "bounces", "end_time",
                "tolerances", "reference_table"});
  Variant v;
  const std::string integ = r.text(r.child(n, key, "integrator"), key + ".integrator");
  const auto kind = integrator_from_string(integ);
  if (!kind)
    r.fail(key + ".integrator", fmt::format("unknown integrator '{}'", integ), n["integrator"]);
  v.integrator = *kind;
  const YAML::Node ts = r.child(n, key, "time_step");
  r.allow_keys(ts, key + ".time_step", {"fraction_of_collision_time", "rule"});
  if (ts["rule"]) {
    if (r.text(ts["rule"], key + ".time_step.rule") != "mfix")
      r.fail(key + ".time_step.rule", "unknown rule (known: mfix)", ts["rule"]);
    v.time_step = {TimeStepSpec::Kind::MfixRule, 0.0};
  } else {
    v.time_step = {TimeStepSpec::Kind::FractionOfCollisionTime,
                   positive(r, r.child(ts, key + ".time_step", "fraction_of_collision_time"),
                            key + ".time_step.fraction_of_collision_time")};
  }
  v.g = positive(r, r.child(n, key, "gravity"), key + ".gravity");
  const std::string rule = r.text(r.child(n, key, "apex_rule"), key + ".apex_rule");
  if (rule == "flight")
    v.rule = ApexProbe::Rule::Flight;
  else if (rule == "velocity_sign_change")
    v.rule = ApexProbe::Rule::VelocitySignChange;
  else
    r.fail(key + ".apex_rule", "must be 'flight' or 'velocity_sign_change'", n["apex_rule"]);
  v.bounces = static_cast<int>(r.integer(r.child(n, key, "bounces"), key + ".bounces"));
  if (v.bounces < 1)
    r.fail(key + ".bounces", "must be >= 1", n["bounces"]);
  v.end_time = positive(r, r.child(n, key, "end_time"), key + ".end_time");
  const YAML::Node tol = r.child(n, key, "tolerances");
  r.require_map(tol, key + ".tolerances");
  for (const auto& kv : tol) {
    const auto name = kv.first.as<std::string>();
    v.tolerances[name] = positive(r, kv.second, key + ".tolerances." + name);
  }
  if (n["reference_table"])
    v.reference_table = r.text(n["reference_table"], key + ".reference_table");
  return v;
}

Config read_config(const std::string& path) {
  const YAML::Node root = load_yaml_file(path);
  const YamlReader r(path);
  r.allow_keys(root, "", {"name", "requirement", "source", "scene", "sweep", "variants", "study"});
  Config c;
  c.file = path;
  c.name = r.text(r.child(root, "", "name"), "name");
  c.requirement = r.text(r.child(root, "", "requirement"), "requirement");
  c.source = r.text(r.child(root, "", "source"), "source");
  c.scene = r.text(r.child(root, "", "scene"), "scene");
  const YAML::Node sweep = r.child(root, "", "sweep");
  r.allow_keys(sweep, "sweep", {"k_n", "e_n"});
  c.k_n = number_list(r, r.child(sweep, "sweep", "k_n"), "sweep.k_n");
  c.e_n = number_list(r, r.child(sweep, "sweep", "e_n"), "sweep.e_n");
  const YAML::Node vars = r.child(root, "", "variants");
  r.require_map(vars, "variants");
  for (const auto& kv : vars) {
    const auto name = kv.first.as<std::string>();
    c.variants.emplace_back(name, read_variant(r, kv.second, "variants." + name));
  }
  if (c.variants.empty() || c.variants.front().first != "default")
    r.fail("variants", "the first variant must be 'default'", vars);
  const YAML::Node st = r.child(root, "", "study");
  r.allow_keys(st, "study",
               {"point", "max_fraction", "min_fraction", "count", "fit_below", "expected_order",
                "order_tolerance", "why"});
  c.study.point = r.text(r.child(st, "study", "point"), "study.point");
  c.study.max_fraction = positive(r, r.child(st, "study", "max_fraction"), "study.max_fraction");
  c.study.min_fraction = positive(r, r.child(st, "study", "min_fraction"), "study.min_fraction");
  c.study.count = static_cast<int>(r.integer(r.child(st, "study", "count"), "study.count"));
  c.study.fit_below = positive(r, r.child(st, "study", "fit_below"), "study.fit_below");
  c.study.order_tolerance =
      positive(r, r.child(st, "study", "order_tolerance"), "study.order_tolerance");
  c.study.why = r.text(r.child(st, "study", "why"), "study.why");
  const YAML::Node eo = r.child(st, "study", "expected_order");
  r.require_map(eo, "study.expected_order");
  for (const auto& kv : eo) {
    const auto name = kv.first.as<std::string>();
    if (!integrator_from_string(name))
      r.fail("study.expected_order." + name, "unknown integrator", kv.first);
    c.study.expected_order[name] = positive(r, kv.second, "study.expected_order." + name);
  }
  return c;
}

// "5e4" for 5.0e4: short labels for CTest names.
std::string stiffness_label(double k) {
  const int e = static_cast<int>(std::floor(std::log10(k)));
  return fmt::format("{:g}e{}", k / std::pow(10.0, e), e);
}

double percent(double value, double reference) {
  return 100.0 * (value - reference) / reference;
}

// MFIX's POST_HEIGHT.dat: blocks headed by KN and DES_EN_INPUT, then rows of
// (bounce, hard-sphere height, MFIX height, percent difference).
using MfixTable = std::map<std::pair<double, double>, std::vector<double>>;

MfixTable read_mfix_table(const std::string& path) {
  std::ifstream in(path);
  if (!in)
    throw InputError(path, "(file)", "cannot be opened for reading");
  MfixTable table;
  double kn = 0, en = 0;
  std::vector<double>* block = nullptr;
  std::string line;
  while (std::getline(in, line)) {
    std::istringstream s(line);
    std::string word;
    s >> word;
    if (word == "KN") {
      s >> word >> kn;
    } else if (word == "DES_EN_INPUT") {
      s >> word >> en;
      block = &table[{kn, en}];
    } else if (block && !word.empty() && std::isdigit(static_cast<unsigned char>(word[0]))) {
      double hs = 0, mfix = 0;
      if (s >> hs >> mfix) {
        if (std::stoi(word) > 0) // row 0 is the release height
          block->push_back(mfix);
      }
    }
  }
  if (table.empty())
    throw InputError(path, "(document)", "no KN / DES_EN_INPUT blocks found");
  return table;
}

class Dem02 final : public Case {
public:
  Dem02(std::string data_root, Config config)
      : root_(std::move(data_root)), c_(std::move(config)) {}

  std::string name() const override { return c_.name; }
  std::string requirement() const override { return c_.requirement; }
  std::string source() const override { return c_.source; }
  std::string tolerances() const override {
    return fmt::format(
        "default: |apex error vs the exact soft-contact solution| <= {} % at every bounce; "
        "mfix: |apex - MFIX's published apex| <= {} % (where these come from: the case's "
        "README.md)",
        variant("default").tolerances.at("error_vs_exact_percent"),
        variant("mfix").tolerances.at("vs_mfix_percent"));
  }

  std::vector<std::string> variants() const override {
    std::vector<std::string> names;
    for (const auto& [n, v] : c_.variants)
      names.push_back(n);
    return names;
  }

  std::vector<Point> points(const std::string&) const override {
    std::vector<Point> pts;
    for (double k : c_.k_n)
      for (double e : c_.e_n)
        pts.push_back(
            {fmt::format("kn{}.en{:.1f}", stiffness_label(k), e), {{"k_n", k}, {"e_n", e}}, {}});
    return pts;
  }

  bool supports_study() const override { return true; }
  StudySpec study_spec() const override { return study_; }

  // The default variant at another integrator and step; errors over the bounces against the
  // exact soft-contact solution (error_vs_exact_pct, column 8).
  StudyRun study_run(const Point& point, const std::string& integrator,
                     double fraction) const override {
    Variant v = variant("default");
    const auto kind = integrator_from_string(integrator);
    if (!kind)
      throw std::invalid_argument("unknown integrator '" + integrator + "'");
    v.integrator = *kind;
    v.time_step = {TimeStepSpec::Kind::FractionOfCollisionTime, fraction};
    const PointResult r = run_with(point, "default", v);
    StudyRun out{
        integrator, fraction, r.stats.dt,          r.stats.steps, r.stats.force_evaluations,
        0.0,        0.0,      r.stats.wall_seconds};
    double sum2 = 0.0;
    for (const auto& row : r.table.rows) {
      const double e = std::abs(row[8]) / 100.0;
      out.max_error = std::max(out.max_error, e);
      sum2 += e * e;
    }
    out.rms_error = r.table.rows.empty() ? 0.0 : std::sqrt(sum2 / r.table.rows.size());
    return out;
  }

  PointResult run(const Point& point, const std::string& variant_name) const override {
    return run_with(point, variant_name, variant(variant_name));
  }

  PointResult run_with(const Point& point, const std::string& variant_name,
                       const Variant& v) const {
    const double k = point.values.at("k_n"), e = point.values.at("e_n");
    Scene s = load_scene(path(c_.scene));
    s.contact.k_n = s.contact.k_n_wall = k;
    s.contact.e_n = s.contact.e_n_wall = e;
    s.gravity = Vec3(0.0, 0.0, -v.g);
    s.integrator = v.integrator;
    s.time_step = v.time_step;
    s.end_time = v.end_time;
    s.outputs = {}; // the verification writes no trajectory
    validate_scene(s);

    const Particles initial = make_particles(s);
    const PlaneWall& floor = floor_of(s);
    const double r = initial.radius[0];
    const double h0 = floor.signed_distance(initial.position[0]);

    PointResult result;
    result.point = point;
    ApexProbe probe(0, floor.normal, v.rule, static_cast<std::size_t>(v.bounces));
    Simulation sim = compose(s);
    const auto start = std::chrono::steady_clock::now();
    std::visit(
        [&](auto& engine) {
          probe.observe(engine.particles());
          engine.run(s.end_time, [&](const auto& en) {
            probe.observe(en.particles());
            return !probe.done();
          });
          result.stats.dt = engine.dt();
          result.stats.steps = engine.steps();
          result.stats.integrator = engine.integrator_name();
          result.stats.force_evaluations = engine.force_evaluations() + 1; // with the initial one
        },
        sim);
    result.stats.wall_seconds =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    // Heights above the floor plane, which is what the formulas speak of.
    std::vector<double> apex = probe.apex_heights();
    for (double& h : apex)
      h -= floor.normal.dot(floor.point);

    const analytic::WallContact contact{initial.mass[0], k, e, v.g, s.contact.end_of_contact};
    if (variant_name == "mfix")
      fill_mfix(result, v, k, e, h0, r, apex);
    else
      fill_default(result, v, contact, h0, r, apex);
    return result;
  }

  bool has_sweep_checks() const override { return true; }

  std::vector<Check> sweep_checks(const std::vector<PointResult>& results,
                                  const std::string& variant_name) const override {
    std::vector<Check> checks;
    if (variant_name != "default")
      return checks;
    // Fig. 4.6: the difference from the hard-sphere formula shrinks as k_n grows. For e_n = 1
    // the exact difference is zero at every k_n, so there is no trend to check.
    for (double e : c_.e_n) {
      if (e >= 1.0)
        continue;
      std::vector<std::pair<double, double>> peak; // (k_n, peak |% diff| over bounces)
      for (const PointResult& p : results) {
        if (p.point.values.at("e_n") != e)
          continue;
        double m = 0.0;
        for (const auto& row : p.table.rows)
          m = std::max(m, std::abs(row[4])); // diff_hs_sim_pct
        peak.emplace_back(p.point.values.at("k_n"), m);
      }
      std::sort(peak.begin(), peak.end());
      for (std::size_t i = 1; i < peak.size(); ++i) {
        const double ratio = peak[i].second / peak[i - 1].second;
        checks.push_back(
            {fmt::format("e_n = {:.1f}: peak |% diff from hard sphere| at k_n = {} "
                         "over that at k_n = {}",
                         e, stiffness_label(peak[i].first), stiffness_label(peak[i - 1].first)),
             ratio, 1.0, ratio < 1.0, "must shrink as k_n grows (seed fig. 4.6)"});
      }
    }
    return checks;
  }

private:
  const Variant& variant(const std::string& name) const {
    for (const auto& [n, v] : c_.variants)
      if (n == name)
        return v;
    throw std::invalid_argument(fmt::format("{}: no variant '{}'", c_.file, name));
  }
  std::string path(const std::string& rel) const {
    return (std::filesystem::path(root_) / rel).string();
  }

  const PlaneWall& floor_of(const Scene& s) const {
    if (const PlaneWall* w = floor_wall(s))
      return *w;
    throw InputError(s.source, "walls", "DEM02 needs a floor: a wall whose normal points up");
  }

  void fill_default(PointResult& result, const Variant& v, const analytic::WallContact& contact,
                    double h0, double r, const std::vector<double>& apex) const {
    const analytic::BounceSeries exact = analytic::exact_bounces(contact, r, h0, v.bounces);
    // A bounce exists where the contact ends and the particle flies. Near rest the last flights
    // are marginal (an exact flight can be 1e-7 m high), so whether a run resolves one depends on
    // errors far below the tolerance. Where one side has no flight its apex is taken as the
    // contact height r (the centre rises no higher while touching): a missed marginal bounce then
    // passes, a missed real one fails by its height.
    const std::size_t n =
        std::min<std::size_t>(std::max(apex.size(), exact.apex.size()), v.bounces);
    result.table.columns = {
        "bounce",     "sim_flew",     "apex_sim_m",        "apex_hard_sphere_m", "diff_hs_sim_pct",
        "exact_flew", "apex_exact_m", "diff_hs_exact_pct", "error_vs_exact_pct"};
    double worst_error = 0.0, worst_diff_gap = 0.0;
    for (std::size_t i = 0; i < n; ++i) {
      const int b = static_cast<int>(i) + 1;
      const bool sim_flew = i < apex.size(), exact_flew = i < exact.apex.size();
      const double h_sim = sim_flew ? apex[i] : r;
      const double h_exact = exact_flew ? exact.apex[i] : r;
      const double hs = analytic::hard_sphere_apex(h0, r, contact.e_n, b);
      const double err = percent(h_sim, h_exact);
      const double d_sim = percent(h_sim, hs), d_exact = percent(h_exact, hs);
      result.table.rows.push_back({double(b), double(sim_flew), h_sim, hs, d_sim,
                                   double(exact_flew), h_exact, d_exact, err});
      worst_error = std::max(worst_error, std::abs(err));
      worst_diff_gap = std::max(worst_diff_gap, std::abs(d_sim - d_exact));
    }
    const double tol = v.tolerances.at("error_vs_exact_percent");
    result.checks.push_back(
        {"max |apex error vs exact soft-contact solution| (%)", worst_error, tol,
         n > 0 && worst_error <= tol,
         fmt::format("the integrator's own error; exact solution: {} flights{}", exact.apex.size(),
                     exact.came_to_rest ? ", then at rest on the spring" : "")});
    result.checks.push_back({"max |sim - exact| of % difference from hard sphere (points)",
                             worst_diff_gap, tol, n > 0 && worst_diff_gap <= tol,
                             "Fig. 4.6's quantity equals the exact model's within the same bound"});
  }

  void fill_mfix(PointResult& result, const Variant& v, double k, double e, double h0, double r,
                 const std::vector<double>& apex) const {
    const MfixTable table = read_mfix_table(path(v.reference_table));
    const auto it = table.find({k, e});
    if (it == table.end())
      throw std::runtime_error(
          fmt::format("{}: no block for KN = {}, DES_EN_INPUT = {}", v.reference_table, k, e));
    const std::vector<double>& mfix = it->second;
    result.table.columns = {"bounce",           "apex_vdem_m",        "apex_mfix_m",
                            "vdem_vs_mfix_pct", "apex_hard_sphere_m", "diff_hs_vdem_pct",
                            "diff_hs_mfix_pct"};
    const std::size_t n = std::min(apex.size(), mfix.size());
    double worst = 0.0;
    for (std::size_t i = 0; i < n; ++i) {
      const int b = static_cast<int>(i) + 1;
      const double hs = analytic::hard_sphere_apex(h0, r, e, b);
      const double d = percent(apex[i], mfix[i]);
      result.table.rows.push_back(
          {double(b), apex[i], mfix[i], d, hs, percent(apex[i], hs), percent(mfix[i], hs)});
      worst = std::max(worst, std::abs(d));
    }
    const double missing =
        std::abs(static_cast<double>(apex.size()) - static_cast<double>(mfix.size()));
    result.checks.push_back({"apexes recorded vs MFIX's table (count difference)", missing, 0.0,
                             missing == 0.0, fmt::format("MFIX lists {} bounces", mfix.size())});
    const double tol = v.tolerances.at("vs_mfix_percent");
    result.checks.push_back({"max |vdem apex - MFIX's published apex| (%)", worst, tol,
                             n > 0 && worst <= tol,
                             "same scheme, step and apex rule as MFIX (case.yaml tolerance)"});
  }

  std::string root_;
  Config c_;
  StudySpec study_ = c_.study;
};

} // namespace

std::unique_ptr<Case> make_dem02_case(const std::string& data_root) {
  const std::string file =
      (std::filesystem::path(data_root) / "verification/cases/dem02_bouncing_particle/case.yaml")
          .string();
  return std::make_unique<Dem02>(data_root, read_config(file));
}

} // namespace vdem::verification

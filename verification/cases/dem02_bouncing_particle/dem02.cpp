// DEM02, the bouncing particle (MFIX verification manual 4.2). See README.md beside this file.
#include "analytic/bounce.hpp"
#include "harness/case_config.hpp"
#include "harness/mfix_table.hpp"
#include "io/scene_yaml.hpp"
#include "io/stl_reader.hpp"
#include "probes/apex_probe.hpp"
#include "simulation/simulation.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <set>

namespace vdem::verification {

namespace {

// How a variant runs the case (read from its case.yaml settings).
struct Variant {
  IntegratorKind integrator;
  TimeStepSpec time_step;
  double g;
  ApexProbe::Rule rule;
  int bounces;
  double end_time;
  EndOfContact end_of_contact; // the exact solution follows the same choice
  double tolerance;            // error_vs_exact_percent, or vs_mfix_percent with a table
  std::string reference_table; // MFIX's published table; empty: compare with the exact solution
  // An STL file whose triangles replace the floor plane (they must lie in it); empty: the plane.
  std::string floor_mesh;
  std::string name;
};

// "5e4" for 5.0e4: short labels for messages.
std::string stiffness_label(double k) {
  const int e = static_cast<int>(std::floor(std::log10(k)));
  return fmt::format("{:g}e{}", k / std::pow(10.0, e), e);
}

double percent(double value, double reference) {
  return 100.0 * (value - reference) / reference;
}

class Dem02 final : public ConfiguredCase {
public:
  using ConfiguredCase::ConfiguredCase;

  // A variant at another integrator and step; errors over the bounces against the exact
  // soft-contact solution (error_vs_exact_pct, column 8).
  StudyRun study_run(const Point& point, const std::string& variant_name,
                     const std::string& integrator, double fraction) const override {
    Variant v = variant(variant_name);
    if (!v.reference_table.empty())
      throw InputError(c_.file(), "study.variant",
                       fmt::format("variant '{}' compares with a published table, a study with "
                                   "the exact solution",
                                   variant_name));
    const auto kind = integrator_from_string(integrator);
    if (!kind)
      throw std::invalid_argument("unknown integrator '" + integrator + "'");
    v.integrator = *kind;
    v.time_step = {TimeStepSpec::Kind::FractionOfCollisionTime, fraction};
    const PointResult r = prepare_with(point, v)();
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

  PointRun prepare(const Point& point, const std::string& variant_name) const override {
    return prepare_with(point, variant(variant_name));
  }

  PointRun prepare_with(const Point& point, const Variant& v) const {
    const double k = point.value("k_n"), e = point.value("e_n");
    Scene s = load_scene(c_.scene());
    s.contact.k_n = s.contact.k_n_wall = k;
    s.contact.e_n = s.contact.e_n_wall = e;
    s.gravity = Vec3(0.0, 0.0, -v.g);
    s.integrator = v.integrator;
    s.time_step = v.time_step;
    s.end_time = v.end_time;
    s.contact.end_of_contact = v.end_of_contact;
    s.outputs = {}; // the verification writes no trajectory
    validate_scene(s);
    const PlaneWall floor = floor_of(s);
    if (!v.floor_mesh.empty())
      triangulate_floor(s, v);
    return [this, point, v, s, floor] { return execute(point, v, s, floor); };
  }

  bool has_sweep_checks() const override { return true; }

  std::vector<Check> sweep_checks(const std::vector<PointResult>& results,
                                  const std::string& variant_name) const override {
    std::vector<Check> checks;
    if (variant_name != "default")
      return checks;
    // Fig. 4.6: the difference from the hard-sphere formula shrinks as k_n grows. For e_n = 1
    // the exact difference is zero at every k_n, so there is no trend to check.
    std::set<double> restitutions;
    for (const PointResult& p : results)
      restitutions.insert(p.point.values.at("e_n"));
    for (double e : restitutions) {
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
      for (std::size_t i = 1; i < peak.size(); ++i)
        checks.push_back(below(
            fmt::format("e_n = {:.1f}: peak |% diff from hard sphere| at k_n = "
                        "{} over that at k_n = {}",
                        e, stiffness_label(peak[i].first), stiffness_label(peak[i - 1].first)),
            peak[i].second / peak[i - 1].second, 1.0, "must shrink as k_n grows (seed fig. 4.6)"));
    }
    return checks;
  }

private:
  Variant variant(const std::string& name) const {
    Variant v;
    v.integrator = c_.integrator(name, "integrator");
    if (c_.has(name, "time_step.rule")) {
      if (c_.text(name, "time_step.rule") != "mfix")
        throw InputError(c_.file(), "variants." + name + ".time_step.rule",
                         "unknown rule (known: mfix)");
      v.time_step = {TimeStepSpec::Kind::MfixRule, 0.0};
    } else {
      v.time_step = {TimeStepSpec::Kind::FractionOfCollisionTime,
                     c_.positive(name, "time_step.fraction_of_collision_time")};
    }
    v.g = c_.positive(name, "gravity");
    const std::string rule = c_.text(name, "apex_rule");
    if (rule == "flight")
      v.rule = ApexProbe::Rule::Flight;
    else if (rule == "velocity_sign_change")
      v.rule = ApexProbe::Rule::VelocitySignChange;
    else
      throw InputError(c_.file(), "variants." + name + ".apex_rule",
                       "must be 'flight' or 'velocity_sign_change'");
    v.bounces = static_cast<int>(c_.integer(name, "bounces"));
    if (v.bounces < 1)
      throw InputError(c_.file(), "variants." + name + ".bounces", "must be >= 1");
    v.end_time = c_.positive(name, "end_time");
    const std::string end = c_.text(name, "end_of_contact");
    if (end == "pull")
      v.end_of_contact = EndOfContact::Pull;
    else if (end == "clamp")
      v.end_of_contact = EndOfContact::Clamp;
    else
      throw InputError(c_.file(), "variants." + name + ".end_of_contact",
                       fmt::format("must be 'pull' or 'clamp', got '{}'", end));
    v.name = name;
    if (c_.has(name, "floor_mesh"))
      v.floor_mesh = c_.data_file(name, "floor_mesh");
    if (c_.has(name, "reference_table")) {
      v.reference_table = c_.data_file(name, "reference_table");
      v.tolerance = c_.tolerance(name, "vs_mfix_percent");
    } else {
      v.tolerance = c_.tolerance(name, "error_vs_exact_percent");
    }
    return v;
  }

  static const PlaneWall& floor_of(const Scene& s) {
    if (const PlaneWall* w = floor_wall(s))
      return *w;
    throw InputError(s.source, "walls", "DEM02 needs a floor: a wall whose normal points up");
  }

  // The floor plane replaced by the variant's mesh, which must lie in it.
  void triangulate_floor(Scene& s, const Variant& v) const {
    const std::string key = "variants." + v.name + ".floor_mesh";
    const PlaneWall* plane = floor_wall(s);
    TriangleMesh mesh;
    try {
      mesh = read_stl(v.floor_mesh);
    } catch (const StlError& e) {
      throw InputError(c_.file(), key, e.what());
    }
    for (const Vec3& x : mesh.vertices)
      if (std::abs(plane->signed_distance(x)) > 1e-12)
        throw InputError(c_.file(), key,
                         fmt::format("vertex ({}, {}, {}) of '{}' is not in the floor plane", x.x(),
                                     x.y(), x.z(), v.floor_mesh));
    mesh.name = plane->name;
    s.walls.erase(s.walls.begin() + (plane - s.walls.data()));
    s.meshes.push_back(std::move(mesh));
    validate_scene(s);
  }

  PointResult execute(const Point& point, const Variant& v, const Scene& s,
                      const PlaneWall& floor) const {
    const double k = s.contact.k_n_wall, e = s.contact.e_n_wall;
    const Particles initial = make_particles(s);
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
    if (!v.reference_table.empty())
      fill_mfix(result, v, k, e, h0, r, apex);
    else
      fill_default(result, v, contact, h0, r, apex);
    return result;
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
    // No bounce compared: NaN, which fails the checks.
    double worst_error = n > 0 ? 0.0 : std::nan(""), worst_diff_gap = worst_error;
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
    result.checks.push_back(at_most(
        "max |apex error vs exact soft-contact solution| (%)", worst_error, v.tolerance,
        fmt::format("the integrator's own error; exact solution: {} flights{}", exact.apex.size(),
                    exact.came_to_rest ? ", then at rest on the spring" : "")));
    result.checks.push_back(
        at_most("max |sim - exact| of % difference from hard sphere (points)", worst_diff_gap,
                v.tolerance, "Fig. 4.6's quantity equals the exact model's within the same bound"));
  }

  void fill_mfix(PointResult& result, const Variant& v, double k, double e, double h0, double r,
                 const std::vector<double>& apex) const {
    // POST_HEIGHT.dat: a block per (KN, DES_EN_INPUT), rows (bounce, hard-sphere height, MFIX
    // height, percent difference); row 0 is the release height.
    const std::vector<MfixBlock> table = read_mfix_table(v.reference_table);
    const MfixBlock* block = find_mfix_block(table, {{"KN", k}, {"DES_EN_INPUT", e}});
    if (!block)
      throw std::runtime_error(
          fmt::format("{}: no block for KN = {}, DES_EN_INPUT = {}", v.reference_table, k, e));
    std::vector<double> mfix;
    for (const auto& row : block->rows)
      if (row.size() >= 3 && row[0] > 0)
        mfix.push_back(row[2]);
    result.table.columns = {"bounce",           "apex_vdem_m",        "apex_mfix_m",
                            "vdem_vs_mfix_pct", "apex_hard_sphere_m", "diff_hs_vdem_pct",
                            "diff_hs_mfix_pct"};
    const std::size_t n = std::min(apex.size(), mfix.size());
    double worst = n > 0 ? 0.0 : std::nan("");
    for (std::size_t i = 0; i < n; ++i) {
      const int b = static_cast<int>(i) + 1;
      const double hs = analytic::hard_sphere_apex(h0, r, e, b);
      const double d = percent(apex[i], mfix[i]);
      result.table.rows.push_back(
          {double(b), apex[i], mfix[i], d, hs, percent(apex[i], hs), percent(mfix[i], hs)});
      worst = std::max(worst, std::abs(d));
    }
    result.checks.push_back(is_true("as many apexes recorded as MFIX's table lists",
                                    apex.size() == mfix.size(),
                                    fmt::format("vdem {}, MFIX {}", apex.size(), mfix.size())));
    result.checks.push_back(
        at_most("max |vdem apex - MFIX's published apex| (%)", worst, v.tolerance,
                "same scheme, step and apex rule as MFIX (case.yaml tolerance)"));
  }
};

} // namespace

std::unique_ptr<Case> make_case_dem02_bouncing_particle(CaseConfig config) {
  return std::make_unique<Dem02>(std::move(config));
}

} // namespace vdem::verification

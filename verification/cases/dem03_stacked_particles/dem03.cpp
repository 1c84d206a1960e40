// DEM03, two stacked particles compressed between two walls. See README.md beside this file.
#include "dem03.hpp"

#include "analytic/stacked_particles.hpp"
#include "simulation/simulation.hpp"
#include "harness/case_config.hpp"
#include "io/scene_yaml.hpp"

#include <fmt/format.h>

#include <chrono>
#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>

namespace vdem::verification {

namespace {

// MFIX's DEM03 tables: blocks headed by DES_EN_INPUT, rows (time, analytic, MFIX, % error).
using MfixSeries = std::map<double, std::vector<std::pair<double, double>>>; // e -> (t, z)

MfixSeries read_mfix_series(const std::string& path) {
  std::ifstream in(path);
  if (!in)
    throw InputError(path, "(file)", "cannot be opened for reading");
  MfixSeries s;
  std::vector<std::pair<double, double>>* block = nullptr;
  std::string line;
  while (std::getline(in, line)) {
    std::istringstream ls(line);
    std::string w;
    ls >> w;
    if (w == "DES_EN_INPUT") {
      double e = 0;
      ls >> w >> e;
      block = &s[e];
    } else if (block && !w.empty() && (std::isdigit(static_cast<unsigned char>(w[0])) != 0)) {
      double analytic = 0, mfix = 0;
      if (ls >> analytic >> mfix)
        block->emplace_back(std::stod(w), mfix);
    }
  }
  if (s.empty())
    throw InputError(path, "(document)", "no DES_EN_INPUT blocks found");
  return s;
}

class Dem03 final : public Case {
public:
  Dem03(std::string root, CaseConfig c) : root_(std::move(root)), c_(std::move(c)) {
    const YamlReader r(c_.file);
    const YAML::Node s = r.child(c_.root, "", "setup");
    const auto get = [&](const char* k) {
      return positive(r, r.child(s, "setup", k), std::string("setup.") + k);
    };
    d_ = get("diameter");
    rho1_ = get("density_bottom");
    rho2_ = get("density_top");
    ceiling_ = get("ceiling");
    k_ = get("k_n");
    z1_ = get("z_bottom");
    z2_ = get("z_top");
    g_ = get("gravity");
    end_ = get("end_time");
    const YAML::Node v = r.child(c_.root, "", "variants");
    const YAML::Node def = r.child(v, "variants", "default");
    fraction_ = positive(r, r.child(def, "variants.default", "fraction_of_collision_time"),
                         "variants.default.fraction_of_collision_time");
    sample_every_ = positive(r, r.child(def, "variants.default", "sample_every"),
                             "variants.default.sample_every");
    const YAML::Node mf = r.child(v, "variants", "mfix");
    const YAML::Node tables = r.child(mf, "variants.mfix", "reference_tables");
    if (!tables.IsSequence() || tables.size() != 2)
      r.fail("variants.mfix.reference_tables", "must list the two files (bottom, top)", tables);
    tables_ = {r.text(tables[0], "variants.mfix.reference_tables[0]"),
               r.text(tables[1], "variants.mfix.reference_tables[1]")};
    for (const char* name : {"default", "mfix"}) {
      const std::string key = fmt::format("variants.{}.integrator", name);
      const std::string integ = r.text(r.child(v[name], key, "integrator"), key);
      if (!integrator_from_string(integ))
        r.fail(key, fmt::format("unknown integrator '{}'", integ), v[name]["integrator"]);
      integrators_[name] = *integrator_from_string(integ);
    }
  }

  std::string name() const override { return c_.name; }
  std::string requirement() const override { return c_.requirement; }
  std::string source() const override { return c_.source; }
  std::string tolerances() const override {
    return fmt::format("default: max |z - z_RK4| <= {} d; mfix: max |z - z_MFIX| <= {} m "
                       "(README.md beside case.yaml)",
                       c_.tolerance("error_over_diameter"), c_.tolerance("vs_mfix_m"));
  }
  std::vector<std::string> variants() const override { return {"default", "mfix"}; }
  std::vector<Point> points(const std::string&) const override { return c_.points; }

  PointResult run(const Point& point, const std::string& variant) const override {
    const double e = point.values.at("e_n");
    const bool mfix = variant == "mfix";
    Scene s;
    s.source = c_.file;
    s.gravity = Vec3(0, 0, -g_);
    s.materials = {{"bottom", rho1_, 0, 0}, {"top", rho2_, 0, 0}};
    s.contact.k_n = s.contact.k_n_wall = k_;
    s.contact.e_n = s.contact.e_n_wall = e;
    s.walls = {{Vec3::Zero(), Vec3::UnitZ(), "floor"},
               {Vec3(0, 0, ceiling_), -Vec3::UnitZ(), "ceiling"}};
    s.particles = {{Vec3(0, 0, z1_), Vec3::Zero(), 0.5 * d_, 0},
                   {Vec3(0, 0, z2_), Vec3::Zero(), 0.5 * d_, 1}};
    s.allow_initial_wall_overlap = true; // it starts compressed
    s.neighbor_search.method = NeighborMethod::AllPairs;
    s.threads = 1;
    s.integrator = integrators_.at(variant);
    s.time_step = mfix ? TimeStepSpec{TimeStepSpec::Kind::MfixRule, 0.0}
                       : TimeStepSpec{TimeStepSpec::Kind::FractionOfCollisionTime, fraction_};
    s.end_time = end_;
    validate_scene(s);
    const double dt = resolve_time_step(s);

    // Sample steps: every sample_every (default), or MFIX's own output times (mfix).
    std::vector<long> sample_steps;
    std::vector<std::pair<double, double>> mfix_z;
    if (mfix) {
      const MfixSeries bottom = read_mfix_series(path(tables_[0]));
      const MfixSeries top = read_mfix_series(path(tables_[1]));
      if (!bottom.count(e) || !top.count(e) || bottom.at(e).size() != top.at(e).size())
        throw std::runtime_error(fmt::format("{}: no matching blocks for e_n = {}", tables_[0], e));
      for (std::size_t k = 0; k < bottom.at(e).size(); ++k) {
        sample_steps.push_back(std::lround(bottom.at(e)[k].first / dt));
        mfix_z.emplace_back(bottom.at(e)[k].second, top.at(e)[k].second);
      }
    } else {
      const long every = std::max(1L, std::lround(sample_every_ / dt));
      for (long n = 0; n * dt <= end_ * (1 + 1e-12); n += every)
        sample_steps.push_back(n);
    }

    PointResult result;
    result.point = point;
    std::vector<std::pair<double, double>> sim_z;
    std::size_t next = 0;
    Simulation sim = compose(s);
    const auto start = std::chrono::steady_clock::now();
    std::visit(
        [&](auto& engine) {
          const auto sample = [&](const auto& en) {
            while (next < sample_steps.size() && sample_steps[next] == en.steps()) {
              sim_z.emplace_back(en.particles().position[0].z(), en.particles().position[1].z());
              ++next;
            }
            return next < sample_steps.size();
          };
          sample(engine);
          engine.run(end_ * 1.01, sample);
          result.stats = {engine.dt(), engine.steps(), 0.0, engine.integrator_name()};
        },
        sim);
    result.stats.wall_seconds =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();

    std::vector<double> times;
    for (long n : sample_steps)
      times.push_back(static_cast<double>(n) * dt);
    const Particles pp = make_particles(s);
    const auto rk4 = analytic::stacked_particles_rk4(
        {0.5 * d_, pp.mass[0], pp.mass[1], ceiling_, k_, e, g_, z1_, z2_}, times);

    result.table.columns =
        mfix ? std::vector<std::string>{"time_s",  "z1_vdem", "z1_mfix", "z2_vdem",
                                        "z2_mfix", "z1_rk4",  "z2_rk4"}
             : std::vector<std::string>{"time_s", "z1_sim", "z1_rk4",
                                        "z2_sim", "z2_rk4", "error_over_d"};
    double worst = 0.0;
    for (std::size_t k = 0; k < sim_z.size(); ++k) {
      const auto [a, b] = sim_z[k];
      if (mfix) {
        const auto [ma, mb] = mfix_z[k];
        worst = std::max({worst, std::abs(a - ma), std::abs(b - mb)});
        result.table.rows.push_back({times[k], a, ma, b, mb, rk4[k].first, rk4[k].second});
      } else {
        const double err = std::max(std::abs(a - rk4[k].first), std::abs(b - rk4[k].second)) / d_;
        worst = std::max(worst, err);
        result.table.rows.push_back({times[k], a, rk4[k].first, b, rk4[k].second, err});
      }
    }
    const double missing = static_cast<double>(sample_steps.size() - sim_z.size());
    result.checks.push_back({"samples not reached", missing, 0.0, missing == 0.0,
                             fmt::format("{} samples asked", sample_steps.size())});
    const double tol = mfix ? c_.tolerance("vs_mfix_m") : c_.tolerance("error_over_diameter");
    result.checks.push_back({mfix ? "max |z_vdem - z_MFIX| (m)" : "max |z_sim - z_RK4| / d", worst,
                             tol, !sim_z.empty() && worst <= tol,
                             mfix ? "MFIX's scheme and step, at MFIX's output times"
                                  : "the integrator's own error (case.yaml tolerance)"});
    return result;
  }

private:
  std::string path(const std::string& rel) const {
    return (std::filesystem::path(root_) / rel).string();
  }
  std::string root_;
  CaseConfig c_;
  double d_, rho1_, rho2_, ceiling_, k_, z1_, z2_, g_, end_, fraction_, sample_every_;
  std::array<std::string, 2> tables_;
  std::map<std::string, IntegratorKind> integrators_;
};

} // namespace

std::unique_ptr<Case> make_dem03_case(const std::string& data_root) {
  return std::make_unique<Dem03>(
      data_root, read_case_config((std::filesystem::path(data_root) /
                                   "verification/cases/dem03_stacked_particles/case.yaml")
                                      .string(),
                                  {"setup", "variants"}));
}

} // namespace vdem::verification

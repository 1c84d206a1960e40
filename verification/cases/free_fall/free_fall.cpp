// FREE_FALL: a particle under gravity alone against x0 + v0 t + g t^2 / 2, for each integrator
// with its known error. See README.md beside this file, and doc/adding-a-case.md, which walks
// through this file.
#include "harness/case_config.hpp"
#include "io/scene_yaml.hpp"
#include "simulation/simulation.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <chrono>
#include <cmath>

namespace vdem::verification {

namespace {

class FreeFall final : public ConfiguredCase {
public:
  using ConfiguredCase::ConfiguredCase;

  // Everything read from case.yaml is read here, before the run: the audit prepares every point
  // and then requires every key to have been read.
  PointRun prepare(const Point& point, const std::string& variant) const override {
    const std::string integrator = point.option("integrator");
    Scene s = load_scene(c_.scene());
    const auto kind = integrator_from_string(integrator);
    if (!kind)
      throw InputError(c_.file(), "sweep.integrator",
                       fmt::format("unknown integrator '{}'", integrator));
    s.integrator = *kind;
    s.outputs = {};
    validate_scene(s);
    const double sample_every = c_.positive(variant, "sample_every");
    const double coefficient = c_.number(variant, "position_error_coefficient." + integrator);
    const double tol_x = c_.tolerance(variant, "position_m");
    const double tol_v = c_.tolerance(variant, "velocity_m_s");
    return [=] {
      const Vec3 x0 = s.particles[0].position, v0 = s.particles[0].velocity, g = s.gravity;
      PointResult result;
      result.point = point;
      result.table.columns = {"time_s",        "z_sim_m",    "z_exact_m",   "error_vs_exact_m",
                              "known_error_m", "residual_m", "vz_error_m_s"};
      double worst_x = 0.0, worst_v = 0.0;
      long every = 0, expected = 0;
      Simulation sim = compose(s);
      const auto start = std::chrono::steady_clock::now();
      std::visit(
          [&](auto& engine) {
            const double dt = engine.dt();
            every = std::max(1L, std::lround(sample_every / dt));
            expected = static_cast<long>(std::floor(s.end_time / dt + 1e-9)) / every + 1;
            const auto sample = [&](const auto& en) {
              if (en.steps() % every != 0)
                return true;
              const double t = static_cast<double>(en.steps()) * dt;
              const Vec3 exact = x0 + v0 * t + 0.5 * g * t * t;
              const Vec3 known = coefficient * g * t * dt; // the scheme's own error
              const Vec3& x = en.particles().position[0];
              const Vec3& v = en.particles().velocity[0];
              const double residual = (x - exact - known).norm();
              const double v_error = (v - (v0 + g * t)).norm();
              worst_x = std::max(worst_x, residual);
              worst_v = std::max(worst_v, v_error);
              result.table.rows.push_back(
                  {t, x.z(), exact.z(), (x - exact).norm(), known.norm(), residual, v_error});
              return true;
            };
            sample(engine);
            engine.run(s.end_time, sample);
            result.stats = {dt, engine.steps(), 0.0, engine.integrator_name(),
                            engine.force_evaluations()};
          },
          sim);
      result.stats.wall_seconds =
          std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
      const long taken = static_cast<long>(result.table.rows.size());
      result.checks.push_back(is_true("every sample reached", taken == expected,
                                      fmt::format("{} of {} samples", taken, expected)));
      result.checks.push_back(at_most(
          "max |x - (x0 + v0 t + g t^2/2) - c g t dt| over the samples (m)", worst_x, tol_x,
          fmt::format("c = {} for {} (case.yaml); round-off bound", coefficient, integrator)));
      result.checks.push_back(at_most("max |v - (v0 + g t)| over the samples (m/s)", worst_v, tol_v,
                                      "every scheme's velocity is exact under constant g"));
      return result;
    };
  }
};

} // namespace

// The factory the generated registry calls: make_case_<folder>.
std::unique_ptr<Case> make_case_free_fall(CaseConfig config) {
  return std::make_unique<FreeFall>(std::move(config));
}

} // namespace vdem::verification

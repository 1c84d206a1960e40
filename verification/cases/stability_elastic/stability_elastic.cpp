// STAB_ELASTIC: e_n = 1 for 1000 bounces. See README.md beside this file.
#include "harness/fit.hpp"
#include "scene/stability.hpp"

#include "stability/bounce_runs.hpp"
#include "stability/stability_case.hpp"

#include <fmt/format.h>

namespace vdem::verification {

namespace {

class StabElastic final : public StabilityCase {
public:
  using StabilityCase::StabilityCase;

  PointRun prepare(const Point& point, const std::string& v) const override {
    const IntegratorKind integ = integrator_option(point);
    const double k = point.value("k_n");
    if (c_.text(v, "step") != "mfix")
      throw InputError(c_.file(), "settings.step", "unknown step rule (known: mfix)");
    const Scene s =
        bouncing_scene(c_.scene(), k, 1.0, integ, {TimeStepSpec::Kind::MfixRule, 0.0}, 1e6);
    const int bounces = static_cast<int>(c_.integer(v, "bounces"));
    const double tol_apex = c_.tolerance(v, "symplectic_apex_relative");
    const double tol_drift = c_.tolerance(v, "symplectic_drift");
    const double factor = c_.tolerance(v, "growth_ratio_factor");
    return [=] {
      const BounceRun run = run_bounces(s, static_cast<std::size_t>(bounces));
      PointResult result;
      result.point = point;
      result.stats = run.stats;
      const double h0 = release_height(s), r = s.particles[0].radius;
      result.table.columns = {"bounce", "apex_m", "relative_to_h0"};
      for (std::size_t i = 0; i < run.apex.size(); ++i)
        if (i < 10 || (i + 1) % 100 == 0) // the first ten, then every hundredth
          result.table.rows.push_back({double(i + 1), run.apex[i], (run.apex[i] - h0) / h0});
      result.checks.push_back(is_true(
          "run stayed stable and made every bounce",
          !run.unstable && static_cast<int>(run.apex.size()) == bounces,
          run.unstable ? run.message : fmt::format("{} of {} bounces", run.apex.size(), bounces)));
      if (run.apex.empty())
        return result;
      // Least-squares slope of ln((h_k - r) / (h0 - r)) against k: the relative growth per bounce.
      std::vector<double> x, y;
      for (std::size_t i = 0; i < run.apex.size(); ++i) {
        x.push_back(double(i + 1));
        y.push_back(std::log((run.apex[i] - r) / (h0 - r)));
      }
      const double measured = least_squares_slope(x, y);
      const double n = static_cast<double>(run.apex.size());
      if (integ != IntegratorKind::AdamsBashforthMfix) {
        double worst = 0.0;
        for (double h : run.apex)
          worst = std::max(worst, std::abs(h - h0) / h0);
        result.checks.push_back(at_most("max |h_k - h0| / h0 over the bounces", worst, tol_apex,
                                        "symplectic: bounded"));
        result.checks.push_back(at_most("|fitted drift of h - r over all bounces|",
                                        std::abs(measured) * n, tol_drift,
                                        "no systematic gain or loss (Adams-Bashforth: +7 % here)"));
        return result;
      }
      // Prediction: the oscillation's amplitude grows by growth_per_contact over a contact (at
      // the wall's omega0 dt), so the rebound energy, and h - r, by its square.
      const Particles p = make_particles(s);
      const double w_dt = std::sqrt(k / p.mass[0]) * resolve_time_step(s);
      const double predicted = 2.0 * std::log(growth_per_contact(integ, w_dt, 0.0));
      const double ratio = measured / predicted;
      result.table.rows.push_back({-1.0, measured, predicted}); // summary row: bounce = -1
      const std::string what =
          fmt::format("measured growth of h - r per bounce {:.4g} % over the (omega0 dt = {:.4g}) "
                      "prediction {:.4g} %",
                      100 * measured, w_dt, 100 * predicted);
      const std::string note =
          "Adams-Bashforth gains energy (MFIX: +0.0055 % per bounce at k_n = 5e4)";
      result.checks.push_back(at_least(what + ", at least", ratio, 1.0 / factor, note));
      result.checks.push_back(at_most(what + ", at most", ratio, factor, note));
      return result;
    };
  }
};

} // namespace

std::unique_ptr<Case> make_case_stability_elastic(CaseConfig config) {
  return std::make_unique<StabElastic>(std::move(config));
}

} // namespace vdem::verification

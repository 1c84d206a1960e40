// STAB_ELASTIC: e_n = 1 for 1000 bounces. See README.md beside this file.
#include "stability_elastic.hpp"

#include "scene/stability.hpp"
#include "stability/bounce_runs.hpp"
#include "stability/stability_case.hpp"

#include <fmt/format.h>

namespace vdem::verification {

namespace {

class StabElastic final : public StabilityCase {
public:
  explicit StabElastic(std::string root)
      : StabilityCase(std::move(root), "stability_elastic", {"bounces", "step"}) {
    const YamlReader r(c_.file);
    bounces_ = static_cast<int>(r.integer(r.child(c_.root, "", "bounces"), "bounces"));
  }

  PointResult run(const Point& point, const std::string&) const override {
    const IntegratorKind integ = integrator_option(point);
    const double k = point.values.at("k_n");
    const Scene s = bouncing_scene(root_, k, 1.0, integ, {TimeStepSpec::Kind::MfixRule, 0.0}, 1e6);
    const BounceRun run = run_bounces(s, static_cast<std::size_t>(bounces_));
    PointResult result;
    result.point = point;
    result.stats = run.stats;
    const double h0 = 0.5, r = 0.1;
    result.table.columns = {"bounce", "apex_m", "relative_to_h0"};
    for (std::size_t i = 0; i < run.apex.size(); ++i)
      if (i < 10 || (i + 1) % 100 == 0) // the first ten, then every hundredth
        result.table.rows.push_back({double(i + 1), run.apex[i], (run.apex[i] - h0) / h0});
    result.checks.push_back({"run stayed stable and made every bounce",
                             double(run.unstable ? -1 : static_cast<int>(run.apex.size())),
                             double(bounces_),
                             !run.unstable && static_cast<int>(run.apex.size()) == bounces_,
                             run.unstable ? run.message : "count of bounces"});
    if (run.apex.empty())
      return result;
    // Least-squares slope of ln((h_k - r) / (h0 - r)) against k: the relative growth per bounce.
    double sk = 0, sy = 0, skk = 0, sky = 0;
    const double n = static_cast<double>(run.apex.size());
    for (std::size_t i = 0; i < run.apex.size(); ++i) {
      const double x = double(i + 1), y = std::log((run.apex[i] - r) / (h0 - r));
      sk += x, sy += y, skk += x * x, sky += x * y;
    }
    const double measured = (n * sky - sk * sy) / (n * skk - sk * sk);
    if (integ != IntegratorKind::AdamsBashforthMfix) {
      double worst = 0.0;
      for (double h : run.apex)
        worst = std::max(worst, std::abs(h - h0) / h0);
      const double tol = c_.tolerance("symplectic_apex_relative");
      result.checks.push_back({"max |h_k - h0| / h0 over the bounces", worst, tol, worst <= tol,
                               "symplectic: bounded"});
      const double drift = std::abs(measured) * n, dtol = c_.tolerance("symplectic_drift");
      result.checks.push_back({"|fitted drift of h - r over all bounces|", drift, dtol,
                               drift <= dtol,
                               "no systematic gain or loss (Adams-Bashforth: +7 % here)"});
      return result;
    }
    // Prediction: the oscillation's amplitude grows by growth_per_contact over a contact (at the
    // wall's omega0 dt), so the rebound energy, and h - r, by its square.
    const Particles p = make_particles(s);
    const double w_dt = std::sqrt(k / p.mass[0]) * resolve_time_step(s);
    const double predicted = 2.0 * std::log(growth_per_contact(integ, w_dt, 0.0));
    const double ratio = measured / predicted, f = c_.tolerance("growth_ratio_factor");
    result.table.rows.push_back({-1.0, measured, predicted}); // summary row: bounce = -1
    result.checks.push_back(
        {fmt::format("measured growth of h - r per bounce {:.4g} % over the "
                     "(omega0 dt = {:.4g}) prediction {:.4g} %",
                     100 * measured, w_dt, 100 * predicted),
         ratio, f, measured > 0.0 && ratio >= 1.0 / f && ratio <= f,
         "Adams-Bashforth gains energy (MFIX: +0.0055 % per bounce at k_n = 5e4)"});
    return result;
  }

private:
  int bounces_ = 0;
};

} // namespace

std::unique_ptr<Case> make_stability_elastic_case(const std::string& data_root) {
  return std::make_unique<StabElastic>(data_root);
}

} // namespace vdem::verification

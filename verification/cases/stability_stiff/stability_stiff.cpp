// STAB_STIFF: stiff contacts, and steps just below and above the stability limit.
#include "stability_stiff.hpp"

#include <numbers>

#include "scene/stability.hpp"
#include "stability/bounce_runs.hpp"
#include "stability/stability_case.hpp"

namespace vdem::verification {

namespace {

class StabStiff final : public StabilityCase {
public:
  explicit StabStiff(std::string root)
      : StabilityCase(std::move(root), "stability_stiff", {"e_n", "fixed_step", "end_time"}) {}

  PointResult run(const Point& point, const std::string&) const override {
    const YamlReader r(c_.file);
    const double e = restitution(r, c_.root["e_n"], "e_n"), k = point.values.at("k_n");
    const IntegratorKind integ = integrator_option(point);
    double dt = positive(r, c_.root["fixed_step"], "fixed_step");
    Scene s = bouncing_scene(root_, k, e, integ, {TimeStepSpec::Kind::Value, dt},
                             positive(r, c_.root["end_time"], "end_time"));
    StepAssessment a = assess_time_step(s);
    const bool near_limit = point.values.count("of_limit") > 0;
    if (near_limit) {
      // A step at this fraction of the limit, on the contact the limit speaks of: the particle
      // starts at rest on the floor pressed to 1.5 times its static overlap, so it oscillates on
      // the spring without leaving it (a linear oscillator, exactly), for many periods.
      dt = point.values.at("of_limit") * a.max_stable_dt;
      s.time_step.value = dt;
      const double static_overlap = make_particles(s).mass[0] * s.gravity.norm() / k;
      s.particles[0].position.z() = s.particles[0].radius - 1.5 * static_overlap;
      s.allow_initial_wall_overlap = true;
      s.end_time = 2000.0 * std::numbers::pi / a.omega0; // 2000 contact durations
      a = assess_time_step(s);
    }
    const bool expect_stable = a.stable();
    PointResult result;
    result.point = point;
    result.table.columns = {"omega0_dt", "stable_limit", "expected_stable",
                            "refused",   "detected",     "max_apex_over_h0"};
    // 1. The check before the run.
    const std::string refusal = refusal_of(s);
    const bool refused = !refusal.empty();
    // 2. The run itself, with the check off.
    s.stability_check = Scene::StabilityPolicy::Off;
    const BounceRun run = run_bounces(s, near_limit ? 1000000 : 3);
    result.stats = run.stats;
    double max_apex = 0.0;
    for (double h : run.apex)
      max_apex = std::max(max_apex, h / 0.5);
    result.table.rows.push_back({a.omega0_dt, a.limit, double(expect_stable), double(refused),
                                 double(run.unstable), max_apex});
    if (expect_stable) {
      result.checks.push_back({"refused before the run (should not be)", double(refused), 0.0,
                               !refused, refusal.empty() ? "below the limit" : refusal});
      result.checks.push_back({"instability reported (should not be)", double(run.unstable), 0.0,
                               !run.unstable, run.unstable ? run.message : "ran"});
      if (near_limit) { // bounded: back at rest on the spring, no flight ever
        const double z = run.end.position[0].z(),
                     z_static =
                         s.particles[0].radius - make_particles(s).mass[0] * s.gravity.norm() / k;
        const double off = std::abs(z - z_static) / (s.particles[0].radius - z_static);
        result.checks.push_back({"|z_end - z_static| / static overlap", off, 0.5, off <= 0.5,
                                 "the oscillation decayed (it started at 0.5)"});
      } else {
        const double tol = c_.tolerance("apex_over_h0");
        result.checks.push_back({"max apex / h0", max_apex, tol,
                                 !run.apex.empty() && max_apex <= tol,
                                 "bounded: e_n < 1 never gains energy"});
      }
    } else {
      const bool names_limit = refusal.find("stable limit") != std::string::npos &&
                               refusal.find("must be below") != std::string::npos;
      result.checks.push_back({"refused before the run, naming the limit and the step needed",
                               double(names_limit), 1.0, refused && names_limit,
                               refused ? refusal : "not refused"});
      result.checks.push_back({"run anyway: instability detected and reported",
                               double(run.unstable), 1.0, run.unstable,
                               run.unstable ? run.message : "went unnoticed"});
    }
    return result;
  }
};

} // namespace

std::unique_ptr<Case> make_stability_stiff_case(const std::string& data_root) {
  return std::make_unique<StabStiff>(data_root);
}

} // namespace vdem::verification

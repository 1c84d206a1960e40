// STAB_FAST: fast impacts are refused, or resolved, or detected; never silent.
#include "scene/stability.hpp"

#include "stability/bounce_runs.hpp"
#include "stability/stability_case.hpp"

#include <cmath>
#include <limits>

namespace vdem::verification {

namespace {

class StabFast final : public StabilityCase {
public:
  using StabilityCase::StabilityCase;

  PointRun prepare(const Point& point, const std::string& v) const override {
    const double dt = c_.positive(v, "step");
    const double w_dt = c_.positive(v, "omega0_dt");
    const double tau = point.value("travel_per_step");
    const double limit = c_.tolerance(v, "refuse_above_travel");
    Scene s = bouncing_scene(c_.scene(), 1.0, c_.restitution(v, "e_n"),
                             IntegratorKind::VelocityVerlet, {TimeStepSpec::Kind::Value, dt}, 1.0);
    const double radius = s.particles[0].radius, m = make_particles(s).mass[0];
    s.gravity = Vec3::Zero();
    s.walls = {{Vec3::Zero(), Vec3::UnitZ(), "floor"}};
    s.contact.k_n = s.contact.k_n_wall = m * std::pow(w_dt / dt, 2);
    const double speed = tau * radius / dt;
    s.particles[0].velocity = Vec3(0, 0, -speed);
    s.end_time = 2.0 * s.particles[0].position.z() / speed + 10.0 * dt / w_dt;
    validate_scene(s);
    return [=] {
      Scene run_scene = s;
      PointResult result;
      result.point = point;
      const std::string refusal = refusal_of(run_scene);
      const bool refused = !refusal.empty();
      run_scene.stability_check = Scene::StabilityPolicy::Off;
      double lowest = std::numeric_limits<double>::infinity(); // the centre's lowest height
      const BounceRun run = run_bounces(run_scene, 1, [&](const auto& en) {
        lowest = std::min(lowest, en.particles().position[0].z());
      });
      result.stats = run.stats;
      const bool rebounded = !run.unstable && run.end.velocity[0].z() > 0.0 && lowest > 0.0;
      result.table.columns = {"travel_per_step", "speed_m_s", "refused",
                              "detected",        "rebounded", "lowest_centre_over_r"};
      result.table.rows.push_back(
          {tau, speed, double(refused), double(run.unstable), double(rebounded), lowest / radius});
      if (tau > limit)
        result.checks.push_back(is_true("refused before the run (fast impact)",
                                        refused && refusal.find("fast impact") != std::string::npos,
                                        refused ? refusal : "not refused"));
      else
        result.checks.push_back(is_true("accepted before the run", !refused,
                                        refused ? refusal : "within the safe travel per step"));
      result.checks.push_back(
          is_true("run anyway: rebounded, or stopped and said so", rebounded || run.unstable,
                  run.unstable ? run.message
                               : (rebounded ? "rebounded, centre never below the floor"
                                            : "the particle went through the floor unnoticed")));
      return result;
    };
  }
};

} // namespace

std::unique_ptr<Case> make_case_stability_fast_impact(CaseConfig config) {
  return std::make_unique<StabFast>(std::move(config));
}

} // namespace vdem::verification

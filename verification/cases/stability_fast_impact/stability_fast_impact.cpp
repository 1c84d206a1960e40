// STAB_FAST: fast impacts are refused, or resolved, or detected; never silent.
#include "stability_fast_impact.hpp"

#include "scene/stability.hpp"
#include "stability/bounce_runs.hpp"
#include "stability/stability_case.hpp"

namespace vdem::verification {

namespace {

class StabFast final : public StabilityCase {
public:
  explicit StabFast(std::string root)
      : StabilityCase(std::move(root), "stability_fast_impact", {"step", "omega0_dt"}) {}

  PointResult run(const Point& point, const std::string&) const override {
    const YamlReader r(c_.file);
    const double dt = positive(r, c_.root["step"], "step");
    const double w_dt = positive(r, c_.root["omega0_dt"], "omega0_dt");
    const double tau = point.values.at("travel_per_step");
    Scene s = bouncing_scene(root_, 1.0, 0.9, IntegratorKind::VelocityVerlet,
                             {TimeStepSpec::Kind::Value, dt}, 1.0);
    const double radius = s.particles[0].radius, m = make_particles(s).mass[0];
    s.gravity = Vec3::Zero();
    s.walls = {{Vec3::Zero(), Vec3::UnitZ(), "floor"}};
    s.contact.k_n = s.contact.k_n_wall = m * std::pow(w_dt / dt, 2);
    const double v = tau * radius / dt;
    s.particles[0].velocity = Vec3(0, 0, -v);
    s.end_time = 2.0 * s.particles[0].position.z() / v + 10.0 * dt / w_dt;
    validate_scene(s);

    PointResult result;
    result.point = point;
    const std::string refusal = refusal_of(s);
    const bool refused = !refusal.empty();
    s.stability_check = Scene::StabilityPolicy::Off;
    double lowest = std::numeric_limits<double>::infinity(); // the centre's lowest height
    const BounceRun run = run_bounces(
        s, 1, [&](const auto& en) { lowest = std::min(lowest, en.particles().position[0].z()); });
    result.stats = run.stats;
    const bool rebounded = !run.unstable && run.end.velocity[0].z() > 0.0 && lowest > 0.0;
    result.table.columns = {"travel_per_step", "speed_m_s", "refused",
                            "detected",        "rebounded", "lowest_centre_over_r"};
    result.table.rows.push_back(
        {tau, v, double(refused), double(run.unstable), double(rebounded), lowest / radius});
    const double limit = c_.tolerance("refuse_above_travel");
    if (tau > limit)
      result.checks.push_back({"refused before the run (fast impact)", double(refused), 1.0,
                               refused && refusal.find("fast impact") != std::string::npos,
                               refused ? refusal : "not refused"});
    else
      result.checks.push_back({"accepted before the run", double(refused), 0.0, !refused,
                               refused ? refusal : "within the safe travel per step"});
    result.checks.push_back({"run anyway: rebounded, or stopped and said so",
                             double(rebounded || run.unstable), 1.0, rebounded || run.unstable,
                             run.unstable
                                 ? run.message
                                 : (rebounded ? "rebounded, centre never below the floor"
                                              : "the particle went through the floor unnoticed")});
    return result;
  }
};

} // namespace

std::unique_ptr<Case> make_stability_fast_impact_case(const std::string& data_root) {
  return std::make_unique<StabFast>(data_root);
}

} // namespace vdem::verification

// STAB_DAMPED: near-critical damping. See README.md beside this file.
#include "stability_damped.hpp"

#include "scene/stability.hpp"
#include "stability/bounce_runs.hpp"
#include "stability/stability_case.hpp"

namespace vdem::verification {

namespace {

class StabDamped final : public StabilityCase {
public:
  explicit StabDamped(std::string root)
      : StabilityCase(std::move(root), "stability_damped",
                      {"k_n", "fraction_of_collision_time", "end_time"}) {}

  PointResult run(const Point& point, const std::string&) const override {
    const YamlReader r(c_.file);
    const double k = positive(r, c_.root["k_n"], "k_n"), e = point.values.at("e_n");
    const Scene s = bouncing_scene(
        root_, k, e, integrator_option(point),
        {TimeStepSpec::Kind::FractionOfCollisionTime,
         positive(r, c_.root["fraction_of_collision_time"], "fraction_of_collision_time")},
        positive(r, c_.root["end_time"], "end_time"));
    const Particles p0 = make_particles(s);
    const double m = p0.mass[0], g = s.gravity.norm(), rad = p0.radius[0];
    // Mechanical energy: kinetic + gravitational (from the floor) + the spring's k delta^2 / 2.
    const auto energy = [&](const Particles& p) {
      const double z = p.position[0].z(), d = std::max(0.0, rad - z);
      return 0.5 * m * p.velocity[0].squaredNorm() + m * g * z + 0.5 * k * d * d;
    };
    const double e0 = energy(p0);
    double worst_rise = 0.0; // above the energy at release
    const BounceRun run = run_bounces(s, 1000, [&](const auto& en) {
      worst_rise = std::max(worst_rise, energy(en.particles()) - e0);
    });
    PointResult result;
    result.point = point;
    result.stats = run.stats;
    const StepAssessment a = assess_time_step(s);
    const double static_overlap = m * g / k;
    const double overlap = rad - run.end.position[0].z(), speed = run.end.velocity[0].norm();
    result.table.columns = {"damped_tc_over_natural", "omega0_dt",        "stable_limit",
                            "final_overlap_m",        "static_overlap_m", "final_speed",
                            "max_energy_rise_over_E0"};
    const CollisionTimes t = collision_times(s);
    result.table.rows.push_back({t.particle_wall / t.particle_wall_natural, a.omega0_dt, a.limit,
                                 overlap, static_overlap, speed, worst_rise / e0});
    result.checks.push_back({"run finished without NaN or instability", run.unstable ? 1.0 : 0.0,
                             0.0, !run.unstable,
                             run.unstable ? run.message : "ran to the end time"});
    result.checks.push_back({"step rule: omega0 dt over the stable limit", a.omega0_dt / a.limit,
                             1.0, std::isfinite(a.omega0_dt) && a.omega0_dt < a.limit,
                             fmt::format("the damped contact lasts {:.3g} times the undamped one",
                                         t.particle_wall / t.particle_wall_natural)});
    const double tol_e = c_.tolerance("energy_rise_relative");
    result.checks.push_back({"max rise of the mechanical energy above its release value / E0",
                             worst_rise / e0, tol_e, worst_rise / e0 <= tol_e, "no energy gain"});
    const double rel = std::abs(overlap - static_overlap) / static_overlap;
    result.checks.push_back(
        {"|final overlap - m g / k_n| / (m g / k_n)", rel, c_.tolerance("rest_overlap_relative"),
         rel <= c_.tolerance("rest_overlap_relative"), "at rest on the spring"});
    result.checks.push_back({"final speed (m/s)", speed, c_.tolerance("rest_speed"),
                             speed <= c_.tolerance("rest_speed"), "at rest"});
    return result;
  }
};

} // namespace

std::unique_ptr<Case> make_stability_damped_case(const std::string& data_root) {
  return std::make_unique<StabDamped>(data_root);
}

} // namespace vdem::verification

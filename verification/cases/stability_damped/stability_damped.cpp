// STAB_DAMPED: near-critical damping. See README.md beside this file.
#include "harness/sums.hpp"
#include "scene/stability.hpp"

#include "stability/bounce_runs.hpp"
#include "stability/stability_case.hpp"

namespace vdem::verification {

namespace {

class StabDamped final : public StabilityCase {
public:
  using StabilityCase::StabilityCase;

  PointRun prepare(const Point& point, const std::string& v) const override {
    const double k = c_.positive(v, "k_n"), e = point.value("e_n");
    const Scene s = bouncing_scene(
        c_.scene(), k, e, integrator_option(point),
        {TimeStepSpec::Kind::FractionOfCollisionTime, c_.positive(v, "fraction_of_collision_time")},
        c_.positive(v, "end_time"));
    const double tol_e = c_.tolerance(v, "energy_rise_relative");
    const double tol_overlap = c_.tolerance(v, "rest_overlap_relative");
    const double tol_speed = c_.tolerance(v, "rest_speed");
    return [=] {
      const Particles p0 = make_particles(s);
      const double m = p0.mass[0], g = s.gravity.norm(), rad = p0.radius[0];
      // Mechanical energy: kinetic + gravitational (from the floor) + the spring's k delta^2 / 2.
      const auto energy = [&](const Particles& p) {
        const double z = p.position[0].z(), d = std::max(0.0, rad - z);
        return kinetic_energy(p) + m * g * z + 0.5 * k * d * d;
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
      result.checks.push_back(is_true("run finished without NaN or instability", !run.unstable,
                                      run.unstable ? run.message : "ran to the end time"));
      result.checks.push_back(below("step rule: omega0 dt over the stable limit",
                                    a.omega0_dt / a.limit, 1.0,
                                    fmt::format("the damped contact lasts {:.3g} times the "
                                                "undamped one",
                                                t.particle_wall / t.particle_wall_natural)));
      result.checks.push_back(at_most("max rise of the mechanical energy above its release value "
                                      "/ E0",
                                      worst_rise / e0, tol_e, "no energy gain"));
      result.checks.push_back(at_most("|final overlap - m g / k_n| / (m g / k_n)",
                                      std::abs(overlap - static_overlap) / static_overlap,
                                      tol_overlap, "at rest on the spring"));
      result.checks.push_back(at_most("final speed (m/s)", speed, tol_speed, "at rest"));
      return result;
    };
  }
};

} // namespace

std::unique_ptr<Case> make_case_stability_damped(CaseConfig config) {
  return std::make_unique<StabDamped>(std::move(config));
}

} // namespace vdem::verification

// STAB_SCALE: 10 um and 1 m spheres, one dimensionless set-up.
#include "stability/bounce_runs.hpp"
#include "stability/stability_case.hpp"

#include <algorithm>
#include <cmath>

namespace vdem::verification {

namespace {

struct ScaleSetup {
  Scene base;
  double K = 0, release = 0, end_over_time_unit = 0;
  std::size_t bounces = 0;
};

// Dimensionless apex heights h/d and apex times t/sqrt(d/g) at diameter d.
std::pair<std::vector<double>, std::vector<double>> dimensionless(const ScaleSetup& u, double d,
                                                                  RunStats* stats) {
  Scene s = u.base;
  s.walls = {{Vec3::Zero(), Vec3::UnitZ(), "floor"}};
  s.particles[0].radius = 0.5 * d;
  s.particles[0].position = Vec3(0, 0, u.release * d);
  const double m = make_particles(s).mass[0], g = s.gravity.norm();
  s.contact.k_n = s.contact.k_n_wall = u.K * m * g / d;
  s.end_time = u.end_over_time_unit * std::sqrt(d / g);
  validate_scene(s);
  std::vector<double> times;
  ApexProbe probe(0, Vec3::UnitZ(), ApexProbe::Rule::Flight, u.bounces);
  Simulation sim = compose(s);
  std::visit(
      [&](auto& en) {
        probe.observe(en.particles());
        en.run(s.end_time, [&](const auto& e2) {
          const std::size_t before = probe.apex_heights().size();
          probe.observe(e2.particles());
          if (probe.apex_heights().size() > before)
            times.push_back(e2.time() / std::sqrt(d / g));
          return !probe.done();
        });
        *stats = {en.dt(), en.steps(), 0.0, en.integrator_name()};
      },
      sim);
  std::vector<double> h = probe.apex_heights();
  for (double& x : h)
    x /= d;
  return {h, times};
}

class StabScale final : public StabilityCase {
public:
  using StabilityCase::StabilityCase;

  PointRun prepare(const Point& point, const std::string& v) const override {
    const double e = point.value("e_n");
    ScaleSetup u;
    u.K = c_.positive(v, "stiffness_number");
    u.bounces = static_cast<std::size_t>(c_.integer(v, "bounces"));
    u.release = c_.positive(v, "release_height_over_d");
    u.end_over_time_unit = c_.positive(v, "end_time_over_sqrt_d_over_g");
    u.base = bouncing_scene(
        c_.scene(), 1.0, e, IntegratorKind::VelocityVerlet,
        {TimeStepSpec::Kind::FractionOfCollisionTime, c_.positive(v, "fraction_of_collision_time")},
        1.0);
    const double d_small = c_.positive(v, "diameters.small");
    const double d_large = c_.positive(v, "diameters.large");
    const double tol = c_.tolerance(v, "relative_difference");
    return [=] {
      PointResult result;
      result.point = point;
      RunStats small_stats;
      const auto small = dimensionless(u, d_small, &small_stats);
      const auto large = dimensionless(u, d_large, &result.stats); // the large run's figures
      result.table.columns = {"bounce", "h_over_d_small", "h_over_d_large", "t_small", "t_large"};
      const std::size_t n = std::min(small.first.size(), large.first.size());
      double worst = n > 0 ? 0.0 : std::nan(""); // nothing compared fails
      for (std::size_t i = 0; i < n; ++i) {
        result.table.rows.push_back(
            {double(i + 1), small.first[i], large.first[i], small.second[i], large.second[i]});
        worst = std::max({worst, std::abs(small.first[i] - large.first[i]) / large.first[i],
                          std::abs(small.second[i] - large.second[i]) / large.second[i]});
      }
      result.checks.push_back(
          is_true("same number of bounces", small.first.size() == large.first.size(),
                  fmt::format("{} and {} bounces", small.first.size(), large.first.size())));
      result.checks.push_back(at_most("max relative difference of h/d and t/sqrt(d/g)", worst, tol,
                                      "scale invariance"));
      return result;
    };
  }
};

} // namespace

std::unique_ptr<Case> make_case_stability_scale(CaseConfig config) {
  return std::make_unique<StabScale>(std::move(config));
}

} // namespace vdem::verification

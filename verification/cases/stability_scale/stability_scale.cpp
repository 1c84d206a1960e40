// STAB_SCALE: 10 um and 1 m spheres, one dimensionless set-up.
#include "stability_scale.hpp"

#include "stability/bounce_runs.hpp"
#include "stability/stability_case.hpp"

namespace vdem::verification {

namespace {

class StabScale final : public StabilityCase {
public:
  explicit StabScale(std::string root)
      : StabilityCase(std::move(root), "stability_scale", {"stiffness_number", "bounces"}) {}

  // Dimensionless apex heights h/d and apex times t/sqrt(d/g) at diameter d.
  std::pair<std::vector<double>, std::vector<double>> dimensionless(double d, double e,
                                                                    RunStats* stats) const {
    const YamlReader r(c_.file);
    const double K = positive(r, c_.root["stiffness_number"], "stiffness_number");
    const auto bounces = static_cast<std::size_t>(r.integer(c_.root["bounces"], "bounces"));
    Scene s = bouncing_scene(root_, 1.0, e, IntegratorKind::VelocityVerlet,
                             {TimeStepSpec::Kind::FractionOfCollisionTime, 1e-3}, 1.0);
    s.walls = {{Vec3::Zero(), Vec3::UnitZ(), "floor"}};
    s.particles[0].radius = 0.5 * d;
    s.particles[0].position = Vec3(0, 0, 2.5 * d);
    const double m = make_particles(s).mass[0], g = s.gravity.norm();
    s.contact.k_n = s.contact.k_n_wall = K * m * g / d;
    s.end_time = 20.0 * std::sqrt(d / g);
    validate_scene(s);
    std::vector<double> times;
    ApexProbe probe(0, Vec3::UnitZ(), ApexProbe::Rule::Flight, bounces);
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

  PointResult run(const Point& point, const std::string&) const override {
    const double e = point.values.at("e_n");
    PointResult result;
    result.point = point;
    RunStats small_stats;
    const auto small = dimensionless(1e-5, e, &small_stats);
    const auto large = dimensionless(1.0, e, &result.stats); // the 1 m run's figures are shown
    result.table.columns = {"bounce", "h_over_d_10um", "h_over_d_1m", "t_10um", "t_1m"};
    double worst = 0.0;
    const std::size_t n = std::min(small.first.size(), large.first.size());
    for (std::size_t i = 0; i < n; ++i) {
      result.table.rows.push_back(
          {double(i + 1), small.first[i], large.first[i], small.second[i], large.second[i]});
      worst = std::max({worst, std::abs(small.first[i] - large.first[i]) / large.first[i],
                        std::abs(small.second[i] - large.second[i]) / large.second[i]});
    }
    result.checks.push_back({"same number of bounces", double(small.first.size()),
                             double(large.first.size()), small.first.size() == large.first.size(),
                             "dimensionless runs"});
    const double tol = c_.tolerance("relative_difference");
    result.checks.push_back({"max relative difference of h/d and t/sqrt(d/g)", worst, tol,
                             n > 0 && worst <= tol, "scale invariance"});
    return result;
  }
};

} // namespace

std::unique_ptr<Case> make_stability_scale_case(const std::string& data_root) {
  return std::make_unique<StabScale>(data_root);
}

} // namespace vdem::verification

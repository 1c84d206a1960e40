// STAB_REST: long rest of a particle and of columns. See README.md beside this file.
#include "stability_rest.hpp"

#include "stability/bounce_runs.hpp"
#include "stability/stability_case.hpp"

namespace vdem::verification {

namespace {

class StabRest final : public StabilityCase {
public:
  explicit StabRest(std::string root)
      : StabilityCase(std::move(root), "stability_rest",
                      {"k_n", "e_n", "steps", "fraction_of_collision_time"}) {}

  PointResult run(const Point& point, const std::string&) const override {
    const YamlReader r(c_.file);
    const double k = positive(r, c_.root["k_n"], "k_n"), e = restitution(r, c_.root["e_n"], "e_n");
    const long steps = r.integer(c_.root["steps"], "steps");
    const int n = static_cast<int>(point.values.at("particles"));
    Scene s = bouncing_scene(
        root_, k, e, integrator_option(point),
        {TimeStepSpec::Kind::FractionOfCollisionTime,
         positive(r, c_.root["fraction_of_collision_time"], "fraction_of_collision_time")},
        1.0);
    const double rad = s.particles[0].radius;
    s.walls = {{Vec3::Zero(), Vec3::UnitZ(), "floor"}}; // a column taller than DEM02's box
    const ParticleSpec one = s.particles[0];
    s.particles.clear();
    for (int i = 0; i < n; ++i) { // touching, at rest
      ParticleSpec p = one;
      p.position = Vec3(0.5, 0.5, rad * (1 + 2 * i));
      s.particles.push_back(p);
    }
    s.neighbor_search.method = NeighborMethod::AllPairs;
    s.threads = 1;
    s.allow_initial_wall_overlap = true; // the bottom one touches the floor exactly
    const double dt = resolve_time_step(s);
    s.end_time = static_cast<double>(steps) * dt;
    validate_scene(s);
    const double mg = make_particles(s).mass[0] * s.gravity.norm();

    PointResult result;
    result.point = point;
    std::vector<double> z_min(n, 1e300), z_max(n, -1e300);
    double v_max = 0.0;
    const long tail_from = steps - steps / 10;
    Simulation sim = compose(s);
    Particles end;
    bool unstable = false;
    std::string message;
    std::visit(
        [&](auto& en) {
          result.stats = {en.dt(), 0, 0.0, en.integrator_name()};
          try {
            en.run(s.end_time, [&](const auto& e2) {
              if (e2.steps() >= tail_from) {
                const Particles& p = e2.particles();
                for (int i = 0; i < n; ++i) {
                  z_min[i] = std::min(z_min[i], p.position[i].z());
                  z_max[i] = std::max(z_max[i], p.position[i].z());
                  v_max = std::max(v_max, p.velocity[i].norm());
                }
              }
              return true;
            });
          } catch (const InstabilityError& err) {
            unstable = true;
            message = err.what();
          }
          result.stats.steps = en.steps();
          end = en.particles();
        },
        sim);
    result.checks.push_back({"ran 1e6 steps without instability", double(unstable), 0.0, !unstable,
                             unstable ? message : "ran"});
    // Contacts from the floor up: the floor carries n m g, the contact above particle i carries
    // (n - 1 - i) m g.
    result.table.columns = {"contact", "overlap_m", "analytic_m", "relative_error", "drift_m"};
    double worst = 0.0, drift = 0.0;
    for (int c = 0; c < n; ++c) {
      const double overlap = c == 0 ? rad - end.position[0].z()
                                    : 2 * rad - (end.position[c].z() - end.position[c - 1].z());
      const double analytic = (n - c) * mg / k;
      const double rel = std::abs(overlap - analytic) / analytic;
      worst = std::max(worst, rel);
      drift = std::max(drift, z_max[c] - z_min[c]);
      result.table.rows.push_back({double(c), overlap, analytic, rel, z_max[c] - z_min[c]});
    }
    const auto check = [&](const char* what, double v, const char* tol, const char* note) {
      result.checks.push_back({what, v, c_.tolerance(tol), v <= c_.tolerance(tol), note});
    };
    check("max |overlap - analytic| / analytic over the contacts", worst, "overlap_relative",
          "each contact carries the weight above it");
    check("max drift of a centre over the last tenth (m)", drift, "drift_m", "no drift");
    check("max speed over the last tenth (m/s)", v_max, "jitter_m_s", "no growing jitter");
    return result;
  }
};

} // namespace

std::unique_ptr<Case> make_stability_rest_case(const std::string& data_root) {
  return std::make_unique<StabRest>(data_root);
}

} // namespace vdem::verification

// PERIODIC_GAS: an elastic gas in a fully periodic box, its momentum kept to round-off and its
// energy within the integrator's bound, for each integrator and search. See README.md beside
// this file.
#include "harness/case_config.hpp"
#include "io/scene_yaml.hpp"
#include "simulation/simulation.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdint>
#include <numbers>
#include <random>

namespace vdem::verification {

namespace {

class PeriodicGas final : public ConfiguredCase {
public:
  using ConfiguredCase::ConfiguredCase;

  PointRun prepare(const Point& point, const std::string& variant) const override {
    const std::string integrator = point.option("integrator");
    const std::string search = point.option("search");
    Scene s = load_scene(c_.scene());
    const auto kind = integrator_from_string(integrator);
    if (!kind)
      throw InputError(c_.file(), "sweep.integrator",
                       fmt::format("unknown integrator '{}'", integrator));
    const auto method = neighbor_method_from_string(search);
    if (!method || *method == NeighborMethod::None)
      throw InputError(c_.file(), "sweep.search", fmt::format("unknown search '{}'", search));
    s.integrator = *kind;
    s.neighbor_search.method = *method;
    s.outputs = {};
    // Random velocities, reproducible from the seed on any platform (the standard
    // distributions are not): 53 random bits to a uniform in [-speed, speed).
    const double speed = c_.positive(variant, "speed");
    std::mt19937_64 rng(static_cast<std::uint64_t>(c_.number(variant, "velocity_seed")));
    const auto uniform = [&] {
      return speed * (2.0 * static_cast<double>(rng() >> 11) * 0x1.0p-53 - 1.0);
    };
    for (ParticleSpec& p : s.particles)
      p.velocity = Vec3(uniform(), uniform(), uniform());
    validate_scene(s);
    const double sample_every = c_.positive(variant, "sample_every");
    const double order = c_.positive(variant, "energy_bound_order." + integrator);
    const double tol_p = c_.tolerance(variant, "momentum_relative");
    const double tol_e = c_.tolerance(variant, "energy_fraction_of_bound");
    const double min_crossing = c_.tolerance(variant, "min_crossing_fraction");
    const double t_c = collision_times(s).particle_particle_natural;
    return [=] {
      PointResult result;
      result.point = point;
      result.table.columns = {"time_s", "momentum_drift_relative", "energy_error_relative",
                              "crossed_fraction", "contacts_through_faces"};
      double worst_p = 0.0, worst_e = 0.0, bound = 0.0, e0 = 0.0;
      long through_total = 0;
      std::size_t crossed_count = 0, n = 0;
      Simulation sim = compose(s);
      const auto start = std::chrono::steady_clock::now();
      std::visit(
          [&](auto& engine) {
            const double dt = engine.dt();
            const double omega_dt = std::numbers::pi * dt / t_c;
            bound = order == 2.0 ? 0.25 * omega_dt * omega_dt : 0.5 * omega_dt;
            const Particles& p0 = engine.particles();
            n = p0.size();
            Vec3 momentum0 = Vec3::Zero();
            double scale = 0.0;
            for (std::size_t i = 0; i < n; ++i) {
              momentum0 += p0.mass[i] * p0.velocity[i];
              scale += p0.mass[i] * p0.velocity[i].norm();
            }
            e0 = engine.energy()->initial;
            const std::vector<std::array<int, 3>> image0 = p0.image;
            std::vector<bool> crossed(n, false);
            const long every = std::max(1L, std::lround(sample_every / dt));
            engine.run(s.end_time, [&](const auto& en) {
              const Particles& p = en.particles();
              Vec3 momentum = Vec3::Zero();
              for (std::size_t i = 0; i < n; ++i) {
                momentum += p.mass[i] * p.velocity[i];
                crossed[i] = crossed[i] || p.image[i] != image0[i];
              }
              worst_p = std::max(worst_p, (momentum - momentum0).norm() / scale);
              worst_e = std::max(worst_e, std::abs(en.energy()->error()) / e0);
              // The contacts touching through a face at this step, from the list's shifts.
              const HalfList& l = en.forces().search()->pairs();
              long through = 0;
              for (std::size_t i = 0; i + 1 < l.offsets.size(); ++i)
                for (std::uint32_t k = l.offsets[i]; k < l.offsets[i + 1]; ++k) {
                  const std::uint32_t j = l.neighbors[k];
                  const double reach = p.radius[i] + p.radius[j];
                  if (l.shift[k] != Vec3::Zero() &&
                      (p.position[i] - p.position[j] - l.shift[k]).squaredNorm() < reach * reach)
                    ++through;
                }
              through_total += through;
              if (en.steps() % every == 0) {
                const std::size_t c =
                    static_cast<std::size_t>(std::count(crossed.begin(), crossed.end(), true));
                result.table.rows.push_back({en.time(), worst_p, worst_e,
                                             static_cast<double>(c) / static_cast<double>(n),
                                             static_cast<double>(through)});
              }
              return true;
            });
            crossed_count =
                static_cast<std::size_t>(std::count(crossed.begin(), crossed.end(), true));
            result.stats = {dt, engine.steps(), 0.0, engine.integrator_name(),
                            engine.force_evaluations()};
          },
          sim);
      result.stats.wall_seconds =
          std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
      result.checks.push_back(at_most("max |P(t) - P(0)| / sum m |v(0)|", worst_p, tol_p,
                                      "pair forces cancel; round-off of m v only (case.yaml)"));
      result.checks.push_back(
          at_most("max |E(t) - E(0)| / E(0), as a fraction of the oscillator's bound",
                  worst_e / bound, tol_e,
                  fmt::format("bound {:.3g} = {} with omega dt = pi dt / t_c = {:.4g}", bound,
                              order == 2.0 ? "(omega dt)^2 / 4" : "omega dt / 2",
                              std::numbers::pi * result.stats.dt / t_c)));
      result.checks.push_back(at_least("fraction of the spheres that crossed a face",
                                       static_cast<double>(crossed_count) / static_cast<double>(n),
                                       min_crossing,
                                       "the run must exercise the faces (case.yaml)"));
      result.checks.push_back(at_least("contact-steps through a face",
                                       static_cast<double>(through_total), 1000.0,
                                       "contacts act through the faces"));
      return result;
    };
  }
};

} // namespace

std::unique_ptr<Case> make_case_periodic_gas(CaseConfig config) {
  return std::make_unique<PeriodicGas>(std::move(config));
}

} // namespace vdem::verification

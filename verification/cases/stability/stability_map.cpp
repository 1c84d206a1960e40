#include "harness/stability_map.hpp"

#include "io/atomic_file.hpp"
#include "scene/stability.hpp"
#include "stability/bounce_runs.hpp"

#include <fmt/format.h>

#include <cstdio>
#include <numbers>
#include <stdexcept>

namespace vdem::verification {

namespace {

// A particle pressed into the floor to 1.1 times its static overlap oscillates on the spring, a
// linear oscillator as long as it never lifts off, for 300 contact durations with the checks
// off. Stable: no instability reported and the contact never lost, i.e. the oscillation grew by
// less than 10 times over 300 contacts (0.77 % per contact on average: the limit curve allows 1 %).
// Lift-off is what an unstable resting contact does first; it may then hop boundedly instead of
// blowing up, which is as wrong for a particle that should rest.
bool oscillation_stable(const std::string& root, IntegratorKind integ, double w_dt, double e) {
  const double k = 5e6;
  Scene s = bouncing_scene(root + "/data/scenes/dem02.yaml", k, e, integ,
                           {TimeStepSpec::Kind::Value, 1e-6}, 1.0);
  const double m = make_particles(s).mass[0], g = s.gravity.norm(), w = std::sqrt(k / m);
  s.time_step.value = w_dt / w;
  const double static_overlap = m * g / k, r = s.particles[0].radius;
  s.particles[0].position.z() = r - 1.1 * static_overlap;
  s.allow_initial_overlap = true;
  s.stability_check = Scene::StabilityPolicy::Off;
  s.end_time = 300.0 * std::numbers::pi / w;
  bool lifted = false;
  const BounceRun run = run_bounces(
      s, 1000000, [&](const auto& en) { lifted = lifted || en.particles().contacts[0] == 0; });
  return !run.unstable && !lifted;
}

} // namespace

int write_stability_map(const std::string& data_root, const std::string& csv_path) {
  AtomicFile f(csv_path); // whole or absent under its name
  f.print("kind,integrator,e_n,omega0_dt,stable\n");
  const IntegratorKind all[] = {IntegratorKind::SymplecticEuler, IntegratorKind::VelocityVerlet,
                                IntegratorKind::AdamsBashforthMfix};
  int disagreements = 0;
  for (IntegratorKind integ : all) {
    for (int i = 0; i <= 60; ++i) { // the limit curve, e_n from 1e-3 to 1
      const double e = std::pow(10.0, -3.0 + 3.0 * i / 60.0);
      f.print("limit,{},{:.6g},{:.6g},\n", to_string(integ), e,
              stability_limit(integ, damping_ratio_from_restitution(e)));
    }
    for (double e : {1.0, 0.9, 0.7, 0.5, 0.3, 0.1, 0.03, 0.01, 0.001}) {
      const double limit = stability_limit(integ, damping_ratio_from_restitution(e));
      for (int j = 0; j < 24; ++j) {
        const double w_dt = 0.05 * std::pow(3.0 / 0.05, j / 23.0); // 0.05 to 3, log-spaced
        const bool stable = oscillation_stable(data_root, integ, w_dt, e);
        f.print("run,{},{:.6g},{:.6g},{}\n", to_string(integ), e, w_dt, stable ? 1 : 0);
        // Disagreement only away from the curve: within 5 % of it either outcome is fair.
        if ((w_dt < 0.95 * limit && !stable) || (w_dt > 1.05 * limit && stable))
          ++disagreements;
      }
    }
  }
  f.commit();
  return disagreements;
}

} // namespace vdem::verification

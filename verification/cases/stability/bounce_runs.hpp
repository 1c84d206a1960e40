#pragma once
// What the stability cases share: DEM02's particle and box with a chosen contact, integrator and
// step, run for a number of bounces, an instability caught and kept as a result.
#include "simulation/simulation.hpp"
#include "harness/case.hpp"
#include "io/scene_yaml.hpp"
#include "probes/apex_probe.hpp"

#include <chrono>
#include <string>
#include <vector>

namespace vdem::verification {

struct BounceRun {
  std::vector<double> apex; // centre heights above the floor, m
  bool unstable = false;    // the run stopped with an InstabilityError
  std::string message;      // its message
  RunStats stats;
  Particles end;
};

// A bouncing-particle scene file (DEM02's, data/scenes/dem02.yaml, for the stability cases) with
// this contact, integrator and step, no outputs.
inline Scene bouncing_scene(const std::string& scene_file, double k_n, double e_n,
                            IntegratorKind integrator, TimeStepSpec step, double end_time) {
  Scene s = load_scene(scene_file);
  s.contact.k_n = s.contact.k_n_wall = k_n;
  s.contact.e_n = s.contact.e_n_wall = e_n;
  s.integrator = integrator;
  s.time_step = step;
  s.end_time = end_time;
  s.outputs = {};
  validate_scene(s);
  return s;
}

// Runs until `bounces` apexes (flight rule) or the end time; an instability ends the run and is
// recorded, not thrown. The observer also sees every state (for energy and rest checks).
template <class Observer>
BounceRun run_bounces(const Scene& s, std::size_t bounces, Observer&& observe) {
  BounceRun r;
  ApexProbe probe(0, Vec3::UnitZ(), ApexProbe::Rule::Flight, bounces);
  Simulation sim = compose(s);
  const auto start = std::chrono::steady_clock::now();
  std::visit(
      [&](auto& e) {
        r.stats.dt = e.dt();
        r.stats.integrator = e.integrator_name();
        probe.observe(e.particles());
        try {
          e.run(s.end_time, [&](const auto& en) {
            probe.observe(en.particles());
            observe(en);
            return !probe.done();
          });
        } catch (const InstabilityError& err) {
          r.unstable = true;
          r.message = err.what();
        }
        r.stats.steps = e.steps();
        r.end = e.particles();
      },
      sim);
  r.stats.wall_seconds =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  r.apex = probe.apex_heights();
  return r;
}

inline BounceRun run_bounces(const Scene& s, std::size_t bounces) {
  return run_bounces(s, bounces, [](const auto&) {});
}

// The message with which the check before a run refuses the scene; empty if it accepts it.
inline std::string refusal_of(const Scene& s) {
  try {
    (void)compose(s);
  } catch (const InputError& e) {
    return e.what();
  }
  return {};
}

inline IntegratorKind integrator_option(const Point& p) {
  const std::string& name = p.option("integrator");
  const auto k = integrator_from_string(name);
  if (!k)
    throw InputError(p.log ? p.log->file() : "(case)", p.origin + ".integrator",
                     "unknown integrator '" + name + "'");
  return *k;
}

// Height of a particle's centre above the scene's floor plane at the start.
inline double release_height(const Scene& s, std::size_t i = 0) {
  const PlaneWall* floor = floor_wall(s);
  if (!floor)
    throw InputError(s.source, "walls", "needs a floor: a wall whose normal points up");
  return floor->signed_distance(s.particles[i].position);
}

} // namespace vdem::verification

#pragma once
// The run every trajectory-sampling case makes: compose the scene, hand the engine to the case
// (which runs it, observing each step as it needs, and reads the end state), and record the
// run's statistics and wall time.
#include "harness/case.hpp"
#include "simulation/simulation.hpp"

#include <chrono>
#include <variant>

namespace vdem::verification {

// Composes s and calls drive(engine) on the engine the scene chose (drive typically calls
// engine.run(s.end_time, observer)); then stats holds the engine's step, steps, integrator and
// force evaluations, and the wall time of drive (the composition excluded).
template <class Drive> void run_timed(const Scene& s, RunStats& stats, Drive&& drive) {
  Simulation sim = compose(s);
  const auto start = std::chrono::steady_clock::now();
  std::visit(
      [&](auto& engine) {
        drive(engine);
        stats = {engine.dt(), engine.steps(), 0.0, engine.integrator_name(),
                 engine.force_evaluations()};
      },
      sim);
  stats.wall_seconds =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
}

} // namespace vdem::verification

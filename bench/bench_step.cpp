// Micro-benchmarks of one time step (Google Benchmark): the DEM02 scene, and the same scene with
// a second, distant particle, which brings in a neighbour search it never needs.
#include "core/simulation.hpp"
#include "io/scene_yaml.hpp"

#include <benchmark/benchmark.h>

#include <string>

namespace {

vdem::Scene dem02(vdem::IntegratorKind integrator) {
  vdem::Scene s = vdem::load_scene(VDEM_DATA_ROOT "/data/scenes/dem02.yaml");
  s.outputs = {};
  s.integrator = integrator;
  s.end_time = 1e9; // never reached: the benchmark decides how many steps
  return s;
}

void run_steps(benchmark::State& state, const vdem::Scene& s) {
  vdem::Simulation sim = vdem::compose(s);
  std::visit(
      [&](auto& e) {
        const long batch = 1000;
        for (auto _ : state)
          e.run(e.time() + (batch - 0.5) * e.dt()); // `batch` steps
        state.SetItemsProcessed(state.iterations() * batch);
        // Seconds per step (printed with an SI prefix: 5.2n is 5.2 ns).
        state.counters["time_per_step"] =
            benchmark::Counter(static_cast<double>(state.iterations() * batch),
                               benchmark::Counter::kIsRate | benchmark::Counter::kInvert);
      },
      sim);
}

void BM_Dem02Step(benchmark::State& state) {
  run_steps(state, dem02(static_cast<vdem::IntegratorKind>(state.range(0))));
}

void BM_Dem02PlusDistantParticleStep(benchmark::State& state) {
  vdem::Scene s = dem02(static_cast<vdem::IntegratorKind>(state.range(0)));
  vdem::ParticleSpec far = s.particles[0];
  far.position = vdem::Vec3(0.15, 0.15, 0.85); // 0.6 m away: never touches the first
  s.particles.push_back(far);
  run_steps(state, s);
}

} // namespace

BENCHMARK(BM_Dem02Step)
    ->ArgName("integrator")
    ->Arg(static_cast<int>(vdem::IntegratorKind::SymplecticEuler))
    ->Arg(static_cast<int>(vdem::IntegratorKind::VelocityVerlet))
    ->Arg(static_cast<int>(vdem::IntegratorKind::AdamsBashforthMfix))
    ->Arg(static_cast<int>(vdem::IntegratorKind::EventRk4));
BENCHMARK(BM_Dem02PlusDistantParticleStep)
    ->ArgName("integrator")
    ->Arg(static_cast<int>(vdem::IntegratorKind::VelocityVerlet));

BENCHMARK_MAIN();

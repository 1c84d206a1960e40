// Micro-benchmarks of the time step (Google Benchmark) on the DEM02 run as the verification case
// runs it: released at rest, through its first 10 bounces (3.5 s, mostly free flight with 10
// contacts), for each integrator; and the same run with a second, distant particle, which brings
// in a neighbour search it never needs. Each iteration starts again from the release, so the
// particle never reaches the resting state that a long continued run would time instead.
#include "core/simulation.hpp"
#include "io/scene_yaml.hpp"

#include <benchmark/benchmark.h>

#include <string>
#include <variant>

namespace {

constexpr double kRunTime = 3.5; // s: the 10th apex of DEM02 at k_n = 5e5, e_n = 0.9 is at ~3.4 s

vdem::Scene dem02(vdem::IntegratorKind integrator) {
  vdem::Scene s = vdem::load_scene(VDEM_DATA_ROOT "/data/scenes/dem02.yaml");
  s.outputs = {};
  s.integrator = integrator;
  s.end_time = kRunTime;
  return s;
}

void run_steps(benchmark::State& state, const vdem::Scene& s) {
  long steps = 0;
  for (auto _ : state) {
    state.PauseTiming();
    vdem::Simulation sim = vdem::compose(s);
    state.ResumeTiming();
    std::visit(
        [&](auto& e) {
          e.run(kRunTime);
          steps += e.steps();
          benchmark::DoNotOptimize(e.particles().position.data());
        },
        sim);
  }
  state.SetItemsProcessed(steps);
  // Seconds per step (printed with an SI prefix: 5.2n is 5.2 ns).
  state.counters["time_per_step"] = benchmark::Counter(
      static_cast<double>(steps), benchmark::Counter::kIsRate | benchmark::Counter::kInvert);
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
    ->Arg(static_cast<int>(vdem::IntegratorKind::EventRk4))
    ->Unit(benchmark::kMillisecond);
BENCHMARK(BM_Dem02PlusDistantParticleStep)
    ->ArgName("integrator")
    ->Arg(static_cast<int>(vdem::IntegratorKind::VelocityVerlet))
    ->Unit(benchmark::kMillisecond);

BENCHMARK_MAIN();

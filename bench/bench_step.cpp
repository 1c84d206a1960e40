// Micro-benchmarks of the time step (Google Benchmark). DEM02 as the verification case runs it:
// released at rest, through its first 10 bounces (3.5 s, mostly free flight, 10 contacts), for
// each integrator, each iteration starting again from the release; the same particle resting
// on the floor (a wall contact every step); and the run with a second, distant particle, which
// brings in a neighbour search it never needs.
#include "io/scene_yaml.hpp"
#include "simulation/simulation.hpp"

#include <benchmark/benchmark.h>

#include <csignal>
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

// What vdem run's observer does after each step when SIGINT or SIGTERM may arrive: read a flag
// (apps/vdem.cpp). BM_Dem02StepSignalChecked times DEM02's steps with it, beside BM_Dem02Step
// without it: run both interleaved (--benchmark_enable_random_interleaving) for the ratio.
volatile std::sig_atomic_t g_signal = 0;

template <bool CheckSignal> void run_steps(benchmark::State& state, const vdem::Scene& s) {
  long steps = 0;
  for (auto _ : state) {
    state.PauseTiming();
    vdem::Simulation sim = vdem::compose(s);
    state.ResumeTiming();
    std::visit(
        [&](auto& e) {
          if constexpr (CheckSignal)
            e.run(kRunTime, [](const auto&) { return g_signal == 0; });
          else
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
  run_steps<false>(state, dem02(static_cast<vdem::IntegratorKind>(state.range(0))));
}
void BM_Dem02StepSignalChecked(benchmark::State& state) {
  run_steps<true>(state, dem02(static_cast<vdem::IntegratorKind>(state.range(0))));
}

// The cost of a step in contact: the DEM02 particle resting on the floor (from 20 s on), timed
// over 1 s of simulated time (136,000 steps).
void BM_Dem02RestingStep(benchmark::State& state) {
  vdem::Scene s = dem02(static_cast<vdem::IntegratorKind>(state.range(0)));
  s.end_time = 1e9;
  vdem::Simulation sim = vdem::compose(s);
  std::visit(
      [&](auto& e) {
        e.run(20.0);
        if (e.particles().contacts[0] != 1)
          state.SkipWithError("the particle is not resting on the floor at 20 s");
        const long start = e.steps();
        for (auto _ : state)
          e.run(e.time() + 1.0);
        const auto steps = static_cast<double>(e.steps() - start);
        state.counters["time_per_step"] =
            benchmark::Counter(steps, benchmark::Counter::kIsRate | benchmark::Counter::kInvert);
      },
      sim);
}

void BM_Dem02PlusDistantParticleStep(benchmark::State& state) {
  vdem::Scene s = dem02(static_cast<vdem::IntegratorKind>(state.range(0)));
  vdem::ParticleSpec far = s.particles[0];
  far.position = vdem::Vec3(0.15, 0.15, 0.85); // 0.6 m away: never touches the first
  s.particles.push_back(far);
  run_steps<false>(state, s);
}

} // namespace

BENCHMARK(BM_Dem02Step)
    ->ArgName("integrator")
    ->Arg(static_cast<int>(vdem::IntegratorKind::SymplecticEuler))
    ->Arg(static_cast<int>(vdem::IntegratorKind::VelocityVerlet))
    ->Arg(static_cast<int>(vdem::IntegratorKind::AdamsBashforthMfix))
    ->Arg(static_cast<int>(vdem::IntegratorKind::EventRk4))
    ->Unit(benchmark::kMillisecond);
BENCHMARK(BM_Dem02StepSignalChecked)
    ->ArgName("integrator")
    ->Arg(static_cast<int>(vdem::IntegratorKind::SymplecticEuler))
    ->Arg(static_cast<int>(vdem::IntegratorKind::VelocityVerlet))
    ->Arg(static_cast<int>(vdem::IntegratorKind::AdamsBashforthMfix))
    ->Arg(static_cast<int>(vdem::IntegratorKind::EventRk4))
    ->Unit(benchmark::kMillisecond);
BENCHMARK(BM_Dem02RestingStep)
    ->ArgName("integrator")
    ->Arg(static_cast<int>(vdem::IntegratorKind::VelocityVerlet))
    ->Unit(benchmark::kMillisecond);
BENCHMARK(BM_Dem02PlusDistantParticleStep)
    ->ArgName("integrator")
    ->Arg(static_cast<int>(vdem::IntegratorKind::VelocityVerlet))
    ->Unit(benchmark::kMillisecond);

BENCHMARK_MAIN();

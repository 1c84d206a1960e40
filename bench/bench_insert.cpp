// Insertion's cost (scene/insertion.hpp): N equal spheres placed at random in a cube at a solid
// fraction of 0.2, for N = 1e4, 1e5 and 1e6; the figure is the time per particle placed. Run:
//   build/bench/vdem_bench_insert
// (doc/performance.md, "Inserting particles").
#include "scene/insertion.hpp"

#include <benchmark/benchmark.h>

#include <cmath>
#include <numbers>

namespace {

void BM_InsertCube(benchmark::State& state) {
  const long n = state.range(0);
  const double r = 0.001, fraction = 0.2;
  // The cube's side for n spheres at this fraction.
  const double side =
      std::cbrt(static_cast<double>(n) * 4.0 / 3.0 * std::numbers::pi * r * r * r / fraction);
  vdem::InsertSpec spec;
  spec.region.max = vdem::Vec3::Constant(side);
  spec.count = n;
  spec.size.radius = r;
  spec.seed = 1;
  for (auto _ : state) {
    const auto placed = vdem::insert_particles(spec, {}, {});
    benchmark::DoNotOptimize(placed.data());
  }
  state.counters["per_particle_s"] =
      benchmark::Counter(static_cast<double>(n), benchmark::Counter::kIsIterationInvariantRate |
                                                     benchmark::Counter::kInvert);
}
BENCHMARK(BM_InsertCube)->Arg(10000)->Arg(100000)->Arg(1000000)->Unit(benchmark::kMillisecond);

} // namespace

BENCHMARK_MAIN();

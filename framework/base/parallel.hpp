#pragma once
// Loops over particles on a given number of OpenMP threads, when there are enough particles to
// pay for it. The thread count is always passed in: nothing here sets OpenMP's process-wide
// default, so one run's count never leaks into the next. Below the threshold the loop is plain
// serial code: an OpenMP region whose `if` clause is false still costs about a microsecond, which
// would dominate a one-particle step.
#include <cstddef>

namespace vdem {

constexpr std::size_t kParallelMinParticles = 4096;

// Whether a loop over n particles runs on `threads` threads.
inline bool runs_parallel(std::size_t n, int threads) {
  return threads > 1 && n >= kParallelMinParticles;
}

template <class F> inline void for_each_index(std::size_t n, int threads, F&& f) {
#ifdef _OPENMP
  if (runs_parallel(n, threads)) {
#pragma omp parallel for schedule(static) num_threads(threads)
    for (std::size_t i = 0; i < n; ++i)
      f(i);
    return;
  }
#else
  (void)threads;
#endif
  for (std::size_t i = 0; i < n; ++i)
    f(i);
}

} // namespace vdem

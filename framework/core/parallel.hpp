#pragma once
// Loops over particles on the engine's OpenMP threads, when there are enough particles to pay
// for it. Below the threshold the loop is plain serial code: an OpenMP region whose `if` clause
// is false still costs about a microsecond, which would dominate a one-particle step.
#include <cstddef>

namespace vdem {

constexpr std::size_t kParallelMinParticles = 4096;

template <class F> inline void for_each_index(std::size_t n, F&& f) {
#ifdef _OPENMP
  if (n >= kParallelMinParticles) {
#pragma omp parallel for schedule(static)
    for (std::size_t i = 0; i < n; ++i)
      f(i);
    return;
  }
#endif
  for (std::size_t i = 0; i < n; ++i)
    f(i);
}

} // namespace vdem

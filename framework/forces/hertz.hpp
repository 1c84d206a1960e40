#pragma once
// Hertz normal contact with the dashpot set from a restitution coefficient, as in LIGGGHTS,
// Chrono and LAMMPS `coeff_restitution` (references.md section 5):
//   S_n = 2 E* sqrt(R* delta), k_n = (4/3) E* sqrt(R* delta) = (2/3) S_n,
//   F_n = k_n delta + 2 sqrt(5/6) |beta| sqrt(S_n m*) d(delta)/dt,  beta = ln e / sqrt(ln^2 e +
//   pi^2).
// E* depends on the two materials, so the law holds a table of it by material pair.
#include "forces/linear_spring_dashpot.hpp"

#include <cmath>
#include <vector>

namespace vdem {

// 1/E* = (1 - nu1^2)/E1 + (1 - nu2^2)/E2; a rigid partner (E2 = infinity) drops its term.
inline double effective_modulus(double e1, double nu1, double e2, double nu2) {
  const double inv = (1.0 - nu1 * nu1) / e1 + (std::isinf(e2) ? 0.0 : (1.0 - nu2 * nu2) / e2);
  return 1.0 / inv;
}

struct Hertz {
  // delta^(3/2) has no continuation below zero: a frozen contact acts with delta clamped at 0.
  static constexpr bool continues_below_zero = false;
  std::vector<double> estar; // E* of material pair (a, b) at a * stride + b, Pa
  int stride = 1;
  double damping_factor = 0.0; // 2 sqrt(5/6) |beta|
  EndOfContact end = EndOfContact::Pull;

  static double damping_factor_from_restitution(double e_n) {
    const double l = std::log(e_n);
    return 2.0 * std::sqrt(5.0 / 6.0) * std::abs(l) / std::sqrt(l * l + M_PI * M_PI);
  }

  double force(double delta, double rate, double m_eff, double r_eff, int a, int b) const {
    const double sn =
        2.0 * estar[static_cast<std::size_t>(a * stride + b)] * std::sqrt(r_eff * delta);
    const double f = (2.0 / 3.0) * sn * delta + damping_factor * std::sqrt(sn * m_eff) * rate;
    return end == EndOfContact::Clamp ? std::max(f, 0.0) : f;
  }
};

} // namespace vdem

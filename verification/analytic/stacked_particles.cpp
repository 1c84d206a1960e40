#include "analytic/stacked_particles.hpp"

#include "contact/linear_spring_dashpot.hpp"

#include <array>
#include <cmath>

namespace vdem::analytic {

std::vector<std::pair<double, double>> stacked_particles_rk4(const StackedParticles& s,
                                                             const std::vector<double>& times,
                                                             double steps_per_unit) {
  using State = std::array<double, 4>; // z1, z2, v1, v2
  const double m12 = s.mass1 * s.mass2 / (s.mass1 + s.mass2);
  const double eta1 = damping_from_restitution(s.e_n, s.mass1, s.k_n);
  const double eta2 = damping_from_restitution(s.e_n, s.mass2, s.k_n);
  const double eta12 = damping_from_restitution(s.e_n, m12, s.k_n);
  const auto rate = [&](const State& x) {
    const auto [z1, z2, v1, v2] = x;
    double f1 = 0.0, f2 = 0.0;
    if (const double d = s.radius - z1; d > 0.0) // floor on 1
      f1 += s.k_n * d - eta1 * v1;
    if (const double d = 2.0 * s.radius - (z2 - z1); d > 0.0) { // 1 on 2
      const double f = s.k_n * d + eta12 * (v1 - v2);
      f1 -= f;
      f2 += f;
    }
    if (const double d = z2 + s.radius - s.ceiling; d > 0.0) // ceiling on 2
      f2 -= s.k_n * d + eta2 * v2;
    return State{v1, v2, f1 / s.mass1 - s.g, f2 / s.mass2 - s.g};
  };
  const double h_max = 1.0 / (steps_per_unit * std::sqrt(s.k_n / m12));
  State x{s.z1, s.z2, 0.0, 0.0};
  double t = 0.0;
  std::vector<std::pair<double, double>> out;
  for (double target : times) {
    while (t < target) {
      const double h = std::min(h_max, target - t);
      const State k1 = rate(x);
      State y;
      for (int i = 0; i < 4; ++i)
        y[i] = x[i] + 0.5 * h * k1[i];
      const State k2 = rate(y);
      for (int i = 0; i < 4; ++i)
        y[i] = x[i] + 0.5 * h * k2[i];
      const State k3 = rate(y);
      for (int i = 0; i < 4; ++i)
        y[i] = x[i] + h * k3[i];
      const State k4 = rate(y);
      for (int i = 0; i < 4; ++i)
        x[i] += h / 6.0 * (k1[i] + 2.0 * k2[i] + 2.0 * k3[i] + k4[i]);
      t = (target - t <= h_max) ? target : t + h;
    }
    out.emplace_back(x[0], x[1]);
  }
  return out;
}

} // namespace vdem::analytic

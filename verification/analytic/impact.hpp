#pragma once
// Normal impact of two bodies without gravity (doc/physics.md sections 1 and 5): closed forms for
// the linear spring-dashpot, and Hertz's elastic impact (Johnson, Contact Mechanics, 1985,
// chapters 4 and 11; the 2.868 constant as Chung and Ooi 2011, Granular Matter 13:643, use it).
#include <cmath>
#include <numbers>

namespace vdem::analytic {

struct LsdImpact {
  double contact_time; // pi / omega_d
  double max_overlap;  // (v/omega_d) e^(-beta t*) sin(omega_d t*), tan(omega_d t*) = omega_d/beta
  double restitution;  // exp(-beta t_c)
};

// Relative approach speed v, effective mass m*, stiffness k, dashpot eta (unclamped contact).
inline LsdImpact lsd_impact(double v, double m_eff, double k, double eta) {
  const double beta = eta / (2.0 * m_eff);
  const double wd = std::sqrt(k / m_eff - beta * beta);
  const double t_peak = std::atan2(wd, beta) / wd;
  return {std::numbers::pi / wd, v / wd * std::exp(-beta * t_peak) * std::sin(wd * t_peak),
          std::exp(-beta * std::numbers::pi / wd)};
}

struct HertzImpact {
  double max_overlap;  // (15 m* v^2 / (16 E* sqrt(R*)))^(2/5)
  double max_force;    // (4/3) E* sqrt(R*) delta_max^(3/2)
  double contact_time; // 2.868 (m*^2 / (R* E*^2 v))^(1/5)
};

// Elastic Hertz impact at relative speed v.
inline HertzImpact hertz_impact(double v, double m_eff, double r_eff, double e_star) {
  const double d = std::pow(15.0 * m_eff * v * v / (16.0 * e_star * std::sqrt(r_eff)), 0.4);
  return {d, 4.0 / 3.0 * e_star * std::sqrt(r_eff) * std::pow(d, 1.5),
          2.868 * std::pow(m_eff * m_eff / (r_eff * e_star * e_star * v), 0.2)};
}

} // namespace vdem::analytic

#include "contact/linear_spring_dashpot.hpp"

#include <numbers>

namespace vdem {

double damping_ratio_from_restitution(double e_n) {
  const double l = std::log(e_n);
  return std::abs(l) / std::sqrt(std::numbers::pi * std::numbers::pi + l * l);
}

double damping_from_restitution(double e_n, double m_eff, double k_n) {
  return 2.0 * damping_ratio_from_restitution(e_n) * std::sqrt(m_eff * k_n);
}

double restitution_from_damping(double eta_n, double m_eff, double k_n) {
  const double beta = eta_n / (2.0 * m_eff);
  return std::exp(-beta * collision_time(k_n, eta_n, m_eff));
}

double collision_time(double k_n, double eta_n, double m_eff) {
  const double beta = eta_n / (2.0 * m_eff);
  return std::numbers::pi / std::sqrt(k_n / m_eff - beta * beta);
}

} // namespace vdem

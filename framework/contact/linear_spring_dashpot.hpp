#pragma once
// Linear spring-dashpot (LSD) normal contact, with the dashpot set from a target restitution as
// MFIX (check_solids_dem) and LIGGGHTS (normal_model_hooke) set it; derivation in doc/physics.md
// section 1.
#include "contact/contact_law.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>

namespace vdem {

// How the force behaves as the contact ends: plain LSD lets the dashpot pull (MFIX, LIGGGHTS
// default); Clamp keeps it >= 0 (LIGGGHTS limitForce, LAMMPS limit_damping, Yade).
enum class EndOfContact { Pull, Clamp };

// Damping ratio zeta = |ln e| / sqrt(pi^2 + ln^2 e); depends on e_n only.
double damping_ratio_from_restitution(double e_n);
// eta_n = 2 zeta sqrt(m* k_n), N s/m.
double damping_from_restitution(double e_n, double m_eff, double k_n);
// Inverse of the above for an unclamped contact without gravity: e = exp(-beta t_c).
double restitution_from_damping(double eta_n, double m_eff, double k_n);
// Damped half-period pi / omega_d, s: the duration of an unclamped contact without gravity.
double collision_time(double k_n, double eta_n, double m_eff);

struct LinearSpringDashpot {
  static constexpr const char* name = "linear_spring_dashpot";
  // A frozen contact (event-locating integrators) may act slightly past zero overlap: the linear
  // law continues there smoothly.
  static constexpr bool continues_below_zero = true;
  double k_n = 0.0;           // N/m
  double two_zeta_sqrt_k = 0; // eta_n = two_zeta_sqrt_k * sqrt(m*), so one law serves any pair
  EndOfContact end = EndOfContact::Pull;

  static LinearSpringDashpot from_restitution(double k_n, double e_n, EndOfContact end) {
    return {k_n, 2.0 * damping_ratio_from_restitution(e_n) * std::sqrt(k_n), end};
  }

  bool operator==(const LinearSpringDashpot&) const = default;

  double eta(double m_eff) const { return two_zeta_sqrt_k * std::sqrt(m_eff); }

  // Normal force magnitude (positive = repulsive) for overlap delta > 0 and its rate.
  double force(double delta, double delta_rate, double m_eff) const {
    const double f = k_n * delta + eta(m_eff) * delta_rate;
    return end == EndOfContact::Clamp ? std::max(f, 0.0) : f;
  }

  // The NormalLaw interface (contact/contact_law.hpp).
  double normal_force(double delta, double rate, const PairProperties& pp) const {
    return force(delta, rate, pp.m_eff);
  }
  double unclamped_force(double delta, double rate, const PairProperties& pp) const {
    return k_n * delta + eta(pp.m_eff) * rate;
  }
  bool clamps() const { return end == EndOfContact::Clamp; }
  double elastic_force(double delta, const PairProperties&) const { return k_n * delta; }
  double stored_energy(double delta, const PairProperties&) const {
    return 0.5 * k_n * delta * delta;
  }
  // Power not stored by the spring: the dashpot's, or the spring's release while clamped.
  double dissipation(double delta, double rate, const PairProperties& pp) const {
    return (force(delta, rate, pp.m_eff) - k_n * delta) * rate;
  }
  LinearFrequency linear_frequency(const PairProperties& pp, double /*impact_speed*/) const {
    const double omega0 = std::sqrt(k_n / pp.m_eff);
    return {omega0, eta(pp.m_eff) / (2.0 * pp.m_eff * omega0)};
  }
  // The undamped half-period pi / omega0, whatever the speed.
  double collision_time(const PairProperties& pp, double /*impact_speed*/) const {
    return std::numbers::pi / std::sqrt(k_n / pp.m_eff);
  }
};
static_assert(NormalContactLaw<LinearSpringDashpot>);

} // namespace vdem

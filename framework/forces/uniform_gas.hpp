#pragma once
// Body forces of a uniform gas on its particles (one-way coupling: the gas is given, the
// particles do not act on it): drag, by the Schiller-Naumann law, and buoyancy, the force of the
// gas's hydrostatic pressure gradient rho_g g on a sphere, -rho_g V g. A scene without a gas
// builds none of this (doc/physics.md section 7).
#include "base/parallel.hpp"
#include "base/particles.hpp"

#include <cmath>
#include <cstddef>
#include <numbers>
#include <vector>

namespace vdem {

enum class DragLaw { SchillerNaumann };

// A scene's `gas:` block: a gas of one density, viscosity and velocity everywhere, at all times.
struct GasSpec {
  double density = 0.0;   // rho_g, kg/m^3
  double viscosity = 0.0; // dynamic viscosity mu_g, Pa s
  Vec3 velocity = Vec3::Zero();
  DragLaw drag = DragLaw::SchillerNaumann;
};

// Schiller and Naumann (1933): C_d = 24/Re (1 + 0.15 Re^0.687), so the drag is Stokes' drag
// times f(Re) = 1 + 0.15 Re^0.687, and F = 3 pi mu d f(Re) (u - v) holds no division: Re = 0
// gives Stokes' law itself. Valid up to Re of about 1000.
inline double schiller_naumann_factor(double re) {
  return 1.0 + 0.15 * std::pow(re, 0.687);
}
// d(f(Re) Re)/dRe: the drag's slope along the slip over Stokes' slope, f + Re f'(Re).
inline double schiller_naumann_slope(double re) {
  return 1.0 + 0.15 * 1.687 * std::pow(re, 0.687);
}

// Particle Reynolds number rho_g d |u - v| / mu_g.
inline double particle_reynolds(const GasSpec& gas, double d, const Vec3& slip) {
  return gas.density * d * slip.norm() / gas.viscosity;
}
// The drag on a sphere of diameter d moving at v, N.
inline Vec3 drag_force(const GasSpec& gas, double d, const Vec3& v) {
  const Vec3 slip = gas.velocity - v;
  return 3.0 * std::numbers::pi * gas.viscosity * d *
         schiller_naumann_factor(particle_reynolds(gas, d, slip)) * slip;
}

// The slip speed |u - v| at which drag balances the net weight m g (1 - rho_g / rho_s) of a
// sphere of diameter d and density rho_s, m/s (0 without gravity or at equal densities).
double terminal_slip_speed(const GasSpec& gas, double d, double density, double g);
// The time a perturbation of the slip along its own direction relaxes in, at Reynolds number
// re: m / (3 pi mu d (f + Re f')), s. It is the fastest mode of the drag's linearisation (across
// the slip it is m / (3 pi mu d f), longer) and so what an explicit step must resolve.
double drag_relaxation_time(const GasSpec& gas, double d, double density, double re);

// The gas as the engine applies it, with each particle's coefficients computed once.
class UniformGas {
public:
  UniformGas(const GasSpec& gas, const Vec3& gravity, const Particles& p)
      : velocity_(gas.velocity) {
    for (std::size_t i = 0; i < p.size(); ++i) {
      const double d = 2.0 * p.radius[i];
      const double volume = std::numbers::pi / 6.0 * d * d * d;
      stokes_rate_.push_back(3.0 * std::numbers::pi * gas.viscosity * d * p.inv_mass[i]);
      reynolds_per_speed_.push_back(gas.density * d / gas.viscosity);
      buoyancy_.push_back(-gas.density * volume * p.inv_mass[i] * gravity);
    }
  }

  // The gas's acceleration of particle i moving at v: buoyancy plus drag over mass.
  [[gnu::always_inline]] Vec3 acceleration(std::size_t i, const Vec3& v) const {
    const Vec3 slip = velocity_ - v;
    const double re = reynolds_per_speed_[i] * slip.norm();
    return buoyancy_[i] + (stokes_rate_[i] * schiller_naumann_factor(re)) * slip;
  }
  // Adds it to every particle's acceleration at its current velocity.
  void add_to(Particles& p, int threads) const {
    for_each_index(p.size(), threads,
                   [&](std::size_t i) { p.acceleration[i] += acceleration(i, p.velocity[i]); });
  }

  // Keeps the coefficients of the particles whose keep[i] is true, as Particles::keep_only does.
  void keep_only(const std::vector<char>& keep) {
    std::size_t n = 0;
    for (std::size_t i = 0; i < keep.size(); ++i)
      if (keep[i]) {
        stokes_rate_[n] = stokes_rate_[i];
        reynolds_per_speed_[n] = reynolds_per_speed_[i];
        buoyancy_[n] = buoyancy_[i];
        ++n;
      }
    stokes_rate_.resize(n);
    reynolds_per_speed_.resize(n);
    buoyancy_.resize(n);
  }

private:
  Vec3 velocity_;
  std::vector<double> stokes_rate_;        // 3 pi mu d / m, 1/s
  std::vector<double> reynolds_per_speed_; // rho_g d / mu, s/m
  std::vector<Vec3> buoyancy_;             // -rho_g V g / m, m/s^2
};

} // namespace vdem

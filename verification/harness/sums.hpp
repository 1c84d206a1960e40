#pragma once
// Totals over the particles that cases and tests check conservation with.
#include "base/particles.hpp"

namespace vdem::verification {

// Total linear momentum, sum of m v (kg m/s).
inline Vec3 momentum(const Particles& p) {
  Vec3 sum = Vec3::Zero();
  for (std::size_t i = 0; i < p.size(); ++i)
    sum += p.mass[i] * p.velocity[i];
  return sum;
}

// Sum of m |v| (kg m/s): the scale a change of momentum is measured against.
inline double momentum_magnitudes(const Particles& p) {
  double sum = 0.0;
  for (std::size_t i = 0; i < p.size(); ++i)
    sum += p.mass[i] * p.velocity[i].norm();
  return sum;
}

// Total translational kinetic energy, sum of m |v|^2 / 2 (J).
inline double kinetic_energy(const Particles& p) {
  double sum = 0.0;
  for (std::size_t i = 0; i < p.size(); ++i)
    sum += 0.5 * p.mass[i] * p.velocity[i].squaredNorm();
  return sum;
}

// Total rotational kinetic energy of solid spheres, sum of (2/5) m r^2 |w|^2 / 2 (J); 0 for
// particles that do not rotate.
inline double rotational_energy(const Particles& p) {
  double e = 0;
  if (!p.rotates())
    return e;
  for (std::size_t i = 0; i < p.size(); ++i)
    e += 0.5 * 0.4 * p.mass[i] * p.radius[i] * p.radius[i] * p.angular_velocity[i].squaredNorm();
  return e;
}

} // namespace vdem::verification

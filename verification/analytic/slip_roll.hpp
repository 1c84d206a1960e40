#pragma once
// A solid sphere (I = 2/5 m r^2) on a flat floor under gravity g (doc/physics.md section 10): slip
// then roll with Coulomb friction (MFIX verification manual, DEM04), and the closed forms of a
// constant rolling-resistance torque (Ai, Chen, Rotter and Ooi 2011, their model A:
// M = mu_r R* F_n against the rolling, R* = r on a wall) on a flat floor and on an incline.
//
// Signs: u is the centre's velocity along the floor, w the spin along n x t (n the floor's
// normal, t the direction of u), so that the contact point, a from the centre, slips at
// u - a w and a sphere rolling without slip has u = a w. The rigid closed forms take a = r;
// lever lets a case use the contact point of a compliant contact (r - delta/2).
#include <algorithm>
#include <cmath>

namespace vdem::analytic {

// Slip, then roll (MFIX DEM04). While slipping the friction force -mu m g sign(s0) gives
// u' = -mu g sign(s0), w' = (5/2) mu g a sign(s0) / r^2, so the slip s = u - a w falls at
// mu g (1 + 5 a^2 / (2 r^2)) (7/2 mu g for a = r) and stops at t_s; after it the sphere rolls at
// constant speed (no rolling resistance).
struct SlipRoll {
  double u0 = 0.0;     // m/s
  double w0 = 0.0;     // rad/s
  double mu = 0.0;     // Coulomb friction coefficient, > 0
  double g = 9.81;     // m/s^2, > 0
  double radius = 0.0; // m
  double lever = 0.0;  // a, m; 0 means the radius

  double arm() const { return lever > 0.0 ? lever : radius; }
  double slip0() const { return u0 - arm() * w0; }
  double slip_deceleration() const {
    const double q = arm() / radius;
    return mu * g * (1.0 + 2.5 * q * q);
  }
  // t_s = |s0| / (mu g (1 + 5 a^2 / (2 r^2))): 2 |s0| / (7 mu g) for a = r (2 u0 / (7 mu g)
  // from rest).
  double slip_time() const { return std::abs(slip0()) / slip_deceleration(); }
  double velocity(double t) const {
    return u0 - std::copysign(mu * g, slip0()) * std::min(t, slip_time());
  }
  double spin(double t) const {
    const double a = arm();
    return w0 +
           std::copysign(2.5 * mu * g * a / (radius * radius), slip0()) * std::min(t, slip_time());
  }
  // u after the slip: (5 u0 + 2 r w0) / 7 for a = r (5 u0 / 7 without initial spin).
  double rolling_velocity() const { return velocity(slip_time()); }
};

// Constant rolling-resistance torque mu_r R* F_n on a sphere on a floor (R* = r, F_n = m g).
// Spinning in place without tangential friction (the set-up of the rolling-decay tests LAMMPS
// runs), only the torque acts: I w' = -mu_r r m g, so w(t) = w0 - 5 mu_r g t / (2 r) until
// it stops at 2 r |w0| / (5 mu_r g).
inline double spin_without_friction(double w0, double mu_r, double g, double radius, double t) {
  const double rate = 2.5 * mu_r * g / radius;
  const double stop = std::abs(w0) / rate;
  // Stopped is exactly 0: w0 - rate * (|w0| / rate) need not round to it (a fused multiply-add).
  return t >= stop ? 0.0 : w0 - std::copysign(rate, w0) * t;
}
// Rolling without slip (friction holds the contact point), the same torque decelerates the
// centre at 5/7 mu_r g: u(t) = u0 - 5 mu_r g t / 7, w = u / r, until it stops at
// 7 u0 / (5 mu_r g). Friction holds while the force it needs, 5/7 mu_r m g, is at most mu m g.
inline double rolling_velocity_with_resistance(double u0, double mu_r, double g, double t) {
  const double rate = 5.0 / 7.0 * mu_r * g;
  return t >= std::abs(u0) / rate ? 0.0 : u0 - std::copysign(rate, u0) * t;
}

// A sphere released at rest on an incline of angle theta (gravity g), friction mu, rolling
// resistance mu_r (torque mu_r r m g cos(theta) against the rolling).
//   at rest   if tan(theta) <= mu_r and tan(theta) <= mu (friction holds the weight's slope
//             component, the torque its moment);
//   rolls     if not at rest and the friction it needs, m g (2/7 sin + 5/7 mu_r cos), is at most
//             mu m g cos: tan(theta) <= (7 mu - 5 mu_r) / 2 (7/2 mu without rolling
//             resistance); a = 5/7 g (sin(theta) - mu_r cos(theta)), alpha = a / r;
//   slides    otherwise: a = g (sin(theta) - mu cos(theta)), and the spin grows at
//             alpha = 5/2 g cos(theta) (mu - mu_r) / r when friction's moment beats the torque
//             (mu > mu_r), else stays 0.
enum class InclineMotion { AtRest, Rolls, Slides };
struct Incline {
  InclineMotion motion = InclineMotion::AtRest;
  double acceleration = 0.0;         // of the centre, down the slope, m/s^2
  double angular_acceleration = 0.0; // rad/s^2, along n x (down the slope)
};
inline Incline incline_motion(double theta, double mu, double mu_r, double g, double radius) {
  const double tn = std::tan(theta), sn = std::sin(theta), cs = std::cos(theta);
  if (tn <= mu_r && tn <= mu)
    return {};
  if (tn <= (7.0 * mu - 5.0 * mu_r) / 2.0) {
    const double a = 5.0 / 7.0 * g * (sn - mu_r * cs);
    return {InclineMotion::Rolls, a, a / radius};
  }
  return {InclineMotion::Slides, g * (sn - mu * cs),
          std::max(0.0, 2.5 * g * cs * (mu - mu_r) / radius)};
}

} // namespace vdem::analytic

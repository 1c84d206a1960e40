#pragma once
// A wall's prescribed rigid motion (a piston, a vibrated floor, a turning impeller): the wall as
// written in the scene is its pose at t = 0, and at time t each of its points x0 stands at
//   x(t) = c + d(t) + R(t) (x0 - c),   d(t) = v t + A sin(2 pi f t),   R(t) = rotation by |w| t
// about w / |w|, with c the centre of rotation (at t = 0; it moves with d). A point of the wall
// moves at d'(t) + w x (x - c - d(t)): that velocity enters a contact's relative velocity (and so
// the dashpots and the friction), and the wall's work on the particles is in the energy balance.
// The motion is prescribed: no force on the wall changes it.
#include "base/particles.hpp"

#include <Eigen/Geometry>

#include <cmath>
#include <numbers>

namespace vdem {

struct WallMotion {
  Vec3 velocity = Vec3::Zero();         // v, m/s: a steady translation
  Vec3 amplitude = Vec3::Zero();        // A, m: an oscillation A sin(2 pi f t) on top of it
  double frequency = 0.0;               // f, Hz
  Vec3 angular_velocity = Vec3::Zero(); // w, rad/s, about the centre (meshes only)
  Vec3 center = Vec3::Zero();           // c, m, at t = 0

  bool moves() const {
    return velocity != Vec3::Zero() || (amplitude != Vec3::Zero() && frequency != 0.0) ||
           angular_velocity != Vec3::Zero();
  }
  bool rotates() const { return angular_velocity != Vec3::Zero(); }
  double omega() const { return 2.0 * std::numbers::pi * frequency; }
  // d(t), m.
  Vec3 displacement(double t) const {
    Vec3 d = velocity * t;
    if (frequency != 0.0)
      d += amplitude * std::sin(omega() * t);
    return d;
  }
  // d'(t), m/s.
  Vec3 translational_velocity(double t) const {
    Vec3 u = velocity;
    if (frequency != 0.0)
      u += amplitude * (omega() * std::cos(omega() * t));
    return u;
  }
  // R(t).
  // stableNorm: a rate as small as 1e-170 rad/s squares to zero, and its axis would be 0 / 0.
  Eigen::Matrix3d rotation(double t) const {
    if (!rotates())
      return Eigen::Matrix3d::Identity();
    return Eigen::AngleAxisd(angular_velocity.stableNorm() * t, angular_velocity.stableNormalized())
        .toRotationMatrix();
  }
  // Where the wall's point x0 (at t = 0) stands at t. Without rotation, x0 + d(t) exactly.
  Vec3 apply(const Vec3& x0, double t) const {
    if (!rotates())
      return x0 + displacement(t);
    return center + displacement(t) + rotation(t) * (x0 - center);
  }
  // The velocity at t of the wall's point that stands at x, m/s.
  Vec3 velocity_at(const Vec3& x, double t) const {
    const Vec3 u = translational_velocity(t);
    if (!rotates())
      return u;
    return u + angular_velocity.cross(x - center - displacement(t));
  }
  // The largest speed of any wall point within `reach` of the centre of rotation, m/s (for the
  // step's stability: the wall's speed adds to a particle's impact speed).
  double max_speed(double reach) const {
    return velocity.norm() + amplitude.norm() * std::abs(omega()) + angular_velocity.norm() * reach;
  }
};

} // namespace vdem

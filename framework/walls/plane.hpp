#pragma once
// Infinite plane walls. The normal points into the domain, so a particle centre inside the domain
// has a positive signed distance and the wall overlap is radius - distance.
#include "base/particles.hpp"

#include <array>
#include <string>

namespace vdem {

struct PlaneWall {
  Vec3 point;  // any point on the plane, m
  Vec3 normal; // unit normal, into the domain
  std::string name;
  // The velocity of the wall's surface, in its plane (a conveyor belt): the plane stays where it
  // is, and a contact's relative velocity is the particle's less this. m/s; zero: at rest.
  Vec3 surface_velocity = Vec3::Zero();

  double signed_distance(const Vec3& x) const { return normal.dot(x - point); }
  double overlap(const Vec3& x, double radius) const { return radius - signed_distance(x); }
};

// The six inward-facing planes of an axis-aligned box [lo, hi].
inline std::array<PlaneWall, 6> make_box(const Vec3& lo, const Vec3& hi) {
  return {{{lo, Vec3::UnitX(), "x_min"},
           {hi, -Vec3::UnitX(), "x_max"},
           {lo, Vec3::UnitY(), "y_min"},
           {hi, -Vec3::UnitY(), "y_max"},
           {lo, Vec3::UnitZ(), "z_min"},
           {hi, -Vec3::UnitZ(), "z_max"}}};
}

} // namespace vdem

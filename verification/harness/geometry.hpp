#pragma once
// Directions that cases build their frames from.
#include "base/particles.hpp" // Vec3

#include <cmath>

namespace vdem::verification {

// A unit vector normal to n (n x e_x, or n x e_y where n is close to e_x): the tangent of an
// oblique impact's frame, the horizontal a plane is tilted towards.
inline Vec3 tangent_to(const Vec3& n) {
  const Vec3 e = std::abs(n.x()) < 0.9 ? Vec3::UnitX() : Vec3::UnitY();
  return n.cross(e).normalized();
}

} // namespace vdem::verification

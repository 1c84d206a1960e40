#pragma once
// Infinite circular cylinder walls: a drum or a pipe holds its particles inside, a post keeps
// them outside. As for a plane, the signed distance of a centre inside the domain is positive
// and the wall overlap is radius - distance; the normal at a centre points from the wall into
// the domain, along the centre's offset from the axis.
//
// A cylinder may turn about its own axis (a rotating drum): it stays where it is, and its
// surface moves at omega axis x (c - point) at a contact point c, which enters a contact's
// relative velocity as a belt's does. The contact laws take the wall as flat at the contact (the
// particle's radius as the effective radius, as on a plane): its curvature enters the geometry
// (distance and normal), not the law.
#include "base/particles.hpp"
#include "walls/motion.hpp"

#include <cmath>
#include <string>

namespace vdem {

struct CylinderWall {
  Vec3 point = Vec3::Zero(); // any point on the axis, m
  Vec3 axis = Vec3::UnitZ(); // unit
  double radius = 1.0;       // m
  bool inside = true;        // the particles are inside (a drum, a pipe); false: outside (a post)
  std::string name;
  double angular_velocity = 0.0; // rad/s about axis (right-handed); zero: at rest
  // A prescribed translation of the whole cylinder (walls/motion.hpp): the fields above are its
  // pose at t = 0. Its own turning is angular_velocity's; its axis does not tilt.
  WallMotion motion = {};

  // The centre's offset from the axis, perpendicular to it.
  Vec3 radial(const Vec3& x) const {
    const Vec3 d = x - point;
    return d - d.dot(axis) * axis;
  }
  double signed_distance(const Vec3& x) const {
    const double d = radial(x).norm();
    return inside ? radius - d : d - radius;
  }
  double overlap(const Vec3& x, double r) const { return r - signed_distance(x); }
  // The unit normal into the domain at a centre x; on the axis itself (inside only, where a
  // sphere as wide as the drum touches it all round) any direction across the axis.
  Vec3 normal(const Vec3& x) const {
    const Vec3 d = radial(x);
    const double n = d.norm();
    const Vec3 out = n > 0.0 ? Vec3(d / n) : axis.unitOrthogonal();
    return inside ? Vec3(-out) : out;
  }
  // The velocity of the surface at a point c on (or near) it, m/s.
  Vec3 surface_velocity(const Vec3& c) const { return angular_velocity * axis.cross(c - point); }
};

} // namespace vdem

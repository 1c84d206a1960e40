#pragma once
// Infinite plane walls. The normal points into the domain, so a particle centre inside the domain
// has a positive signed distance and the wall overlap is radius - distance.
#include "base/particles.hpp"
#include "walls/motion.hpp"

#include <array>
#include <cmath>
#include <string>

namespace vdem {

struct PlaneWall {
  Vec3 point;  // any point on the plane, m
  Vec3 normal; // unit normal, into the domain
  std::string name;
  // The velocity of the wall's surface, in its plane (a conveyor belt): the plane stays where it
  // is, and a contact's relative velocity is the particle's less this. m/s; zero: at rest.
  Vec3 surface_velocity = Vec3::Zero();
  // The radius of a circular opening centred at `point` (a silo's orifice), m; zero: none. A
  // plane with an opening is a plate: two-sided (what falls through the opening is below it),
  // and its opening's rim is an edge a sphere can rest on.
  double opening = 0.0;
  // A prescribed translation of the whole plane (a piston, a vibrated floor): walls/motion.hpp.
  // The fields above are its pose at t = 0; a plane does not rotate (a tilting flap is a mesh).
  WallMotion motion = {};

  double signed_distance(const Vec3& x) const { return normal.dot(x - point); }
  double overlap(const Vec3& x, double radius) const { return radius - distance(x); }
  // The distance a contact sees: the signed distance of a plane; for a plate, the distance to the
  // nearest point of the plate, on its face or its rim.
  double distance(const Vec3& x) const {
    if (!(opening > 0.0))
      return signed_distance(x);
    const double h = signed_distance(x);
    const double rho = (x - point - h * normal).norm();
    return rho >= opening ? std::abs(h) : std::hypot(h, opening - rho);
  }
  // The unit normal from the plate's nearest point to x (a plane: its normal).
  Vec3 normal_at(const Vec3& x) const {
    if (!(opening > 0.0))
      return normal;
    const double h = signed_distance(x);
    const Vec3 e = x - point - h * normal;
    const double rho = e.norm();
    if (rho >= opening)
      return h < 0.0 ? Vec3(-normal) : normal;
    const Vec3 out = rho > 0.0 ? Vec3(e / rho) : normal.unitOrthogonal();
    const Vec3 d = x - (point + opening * out);
    const double n = d.norm();
    return n > 0.0 ? Vec3(d / n) : normal;
  }
};

// The six inward-facing planes of an axis-aligned box [lo, hi].
inline std::array<PlaneWall, 6> make_box(const Vec3& lo, const Vec3& hi) {
  const auto wall = [](const Vec3& point, const Vec3& normal, const char* name) {
    PlaneWall w;
    w.point = point;
    w.normal = normal;
    w.name = name;
    return w;
  };
  return {wall(lo, Vec3::UnitX(), "x_min"), wall(hi, -Vec3::UnitX(), "x_max"),
          wall(lo, Vec3::UnitY(), "y_min"), wall(hi, -Vec3::UnitY(), "y_max"),
          wall(lo, Vec3::UnitZ(), "z_min"), wall(hi, -Vec3::UnitZ(), "z_max")};
}

} // namespace vdem

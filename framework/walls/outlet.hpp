#pragma once
// Outlets: regions that take particles out of a run. After each step, a particle whose centre
// lies in an outlet's region leaves the run; the outlet counts it and its mass, and the engine
// logs when it left (the discharge's time series). A region is a box, a finite cylinder, or the
// half-space a plane's normal points into (all the space below a silo's floor, say).
#include "base/particles.hpp"

#include <string>

namespace vdem {

struct OutletRegion {
  enum class Kind { Box, Cylinder, HalfSpace };
  Kind kind = Kind::HalfSpace;
  Vec3 min = Vec3::Zero(), max = Vec3::Zero();       // Box
  Vec3 base = Vec3::Zero(), axis = Vec3::UnitZ();    // Cylinder: from base along axis (unit)
  double radius = 0.0, length = 0.0;                 // Cylinder
  Vec3 point = Vec3::Zero(), normal = Vec3::UnitZ(); // HalfSpace: (x - point) . normal >= 0

  // Boundaries included.
  bool contains(const Vec3& x) const {
    switch (kind) {
    case Kind::Box:
      return (x.array() >= min.array()).all() && (x.array() <= max.array()).all();
    case Kind::Cylinder: {
      const Vec3 d = x - base;
      const double a = d.dot(axis);
      return a >= 0.0 && a <= length && (d - a * axis).squaredNorm() <= radius * radius;
    }
    case Kind::HalfSpace:
      return (x - point).dot(normal) >= 0.0;
    }
    return false;
  }
};

struct Outlet {
  std::string name;
  OutletRegion region;
};

// One particle that left through an outlet: when, which outlet, and the particle as it left.
struct OutflowEvent {
  double time = 0.0; // s, the end of the step it left in
  int outlet = 0;    // index into the scene's outlets
  int id = 0;        // the particle's id
  double radius = 0.0, mass = 0.0;
  Vec3 position = Vec3::Zero(), velocity = Vec3::Zero();
};

// What an outlet took so far.
struct OutletTally {
  long count = 0;
  double mass = 0.0; // kg
};

} // namespace vdem

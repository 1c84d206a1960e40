#pragma once
// Reference solutions for a sphere bouncing on a rigid floor under gravity.
#include "contact/linear_spring_dashpot.hpp"

#include <vector>

namespace vdem::analytic {

// Hard-sphere apex of the centre after bounce k (MFIX manual eq. 4.11, with the "+ r" that
// its k = 1 form drops): h_k = (h0 - r) e^(2k) + r.
double hard_sphere_apex(double h0, double radius, double e_n, int k);

struct WallContact {
  double mass; // kg (particle-wall: m* = m)
  double k_n;  // N/m
  double e_n;  // target restitution; the dashpot follows from it
  double g;    // gravity magnitude pressing the particle into the wall, m/s^2 (may be 0)
  EndOfContact end = EndOfContact::Pull;
};

struct ContactOutcome {
  bool separates;     // false: the particle never leaves the wall (it comes to rest)
  double duration;    // s, from impact to the end of contact (force zero, or clamp release)
  double overlap_end; // m, overlap when the force stops acting (0 when unclamped)
  double speed_out;   // m/s, speed away from the wall when the force stops acting
  double max_overlap; // m
};

// Exact solution of m d'' + eta d' + k d = m g from d(0) = 0, d'(0) = v_in > 0: closed form
// during contact, bisection to round-off for its end (doc/physics.md section 2; the same
// contact solution as the MFIX verification manual's DEM01 analytic solution).
ContactOutcome exact_wall_contact(const WallContact& c, double v_in);

struct BounceSeries {
  std::vector<double> apex;         // centre height after each bounce, m
  std::vector<double> impact_speed; // speed at each impact, m/s
  std::vector<double> contact_time; // duration of each contact, s
  bool came_to_rest = false;        // the last contact did not end
};

// Successive bounces of a sphere released at rest with its centre at h0 above the floor plane.
// Free flight under gravity is exact, so this is exact to round-off. Needs g > 0.
BounceSeries exact_bounces(const WallContact& c, double radius, double h0, int max_bounces);

// Centre height at rest on the spring: r - m g / k.
double resting_height(const WallContact& c, double radius);

} // namespace vdem::analytic

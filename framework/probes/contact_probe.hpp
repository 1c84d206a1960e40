#pragma once
// Follows one contact (a pair of particles, or a particle and a wall) through a collision: its
// start and end (interpolated between steps), the largest overlap and force, and the normal
// velocities before and after.
#include "base/particles.hpp"
#include "walls/plane.hpp"

#include <algorithm>
#include <optional>

namespace vdem {

class ContactProbe {
public:
  // The contact of particles i and j.
  static ContactProbe pair(std::size_t i, std::size_t j) {
    return ContactProbe(i, j, std::nullopt);
  }
  // The contact of particle i and a wall.
  static ContactProbe wall(std::size_t i, const PlaneWall& w) { return ContactProbe(i, 0, w); }

  // Call with the state at the start, then after every step.
  void observe(double t, const Particles& p) {
    const double d = overlap(p);
    const double vn = normal_velocity(p);
    if (!started_) {
      started_ = true;
    } else if (previous_overlap_ <= 0.0 && d > 0.0 && !start_) {
      start_ = crossing(t, d);
      speed_in_ = -previous_vn_; // approach speed just before the contact
    } else if (start_ && !end_ && previous_overlap_ > 0.0 && d <= 0.0) {
      end_ = crossing(t, d);
      speed_out_ = vn;
    }
    if (start_ && !end_) {
      max_overlap_ = std::max(max_overlap_, d);
      max_force_ = std::max(max_force_, force_along_normal(p));
    }
    previous_t_ = t;
    previous_overlap_ = d;
    previous_vn_ = vn;
  }

  bool finished() const { return end_.has_value(); }
  double contact_time() const { return *end_ - *start_; }
  double max_overlap() const { return max_overlap_; }
  double max_force() const { return max_force_; }
  double speed_in() const { return speed_in_; }
  double speed_out() const { return speed_out_; }
  double restitution() const { return speed_out_ / speed_in_; }

private:
  ContactProbe(std::size_t i, std::size_t j, std::optional<PlaneWall> w) : i_(i), j_(j), wall_(w) {}

  double overlap(const Particles& p) const {
    if (wall_)
      return wall_->overlap(p.position[i_], p.radius[i_]);
    return p.radius[i_] + p.radius[j_] - (p.position[i_] - p.position[j_]).norm();
  }
  Vec3 normal(const Particles& p) const {
    return wall_ ? wall_->normal : (p.position[i_] - p.position[j_]).normalized();
  }
  // Separation speed along the normal (> 0: moving apart).
  double normal_velocity(const Particles& p) const {
    const Vec3 v = wall_ ? p.velocity[i_] : Vec3(p.velocity[i_] - p.velocity[j_]);
    return v.dot(normal(p));
  }
  // Magnitude of the contact force on particle i along the normal (for a lone pair or wall
  // contact, the whole contact force on i).
  double force_along_normal(const Particles& p) const { return p.force[i_].dot(normal(p)); }
  // Linear interpolation of the time the overlap crossed zero between the last two samples.
  double crossing(double t, double d) const {
    const double s = previous_overlap_ / (previous_overlap_ - d);
    return previous_t_ + s * (t - previous_t_);
  }

  std::size_t i_, j_;
  std::optional<PlaneWall> wall_;
  bool started_ = false;
  std::optional<double> start_, end_;
  double previous_t_ = 0, previous_overlap_ = 0, previous_vn_ = 0;
  double max_overlap_ = 0, max_force_ = 0, speed_in_ = 0, speed_out_ = 0;
};

} // namespace vdem

#pragma once
// Records the apex heights of one particle's bounces (height measured against gravity).
#include "base/particles.hpp"

#include <algorithm>
#include <cstddef>
#include <vector>

namespace vdem {

class ApexProbe {
public:
  enum class Rule {
    // An apex is the top of each free flight (between the end of one contact and the start of
    // the next): only real bounces count. In flight under constant gravity a trajectory sampled
    // at equal steps lies on a parabola for every integrator here, so the top is the vertex of
    // the parabola through the last three samples, not the highest sample (which would add a
    // second-order sampling error, g dt^2 / 8, to what is measured).
    Flight,
    // MFIX DEM02's rule: at every step where v_z changes sign from + to -, the larger of the two
    // sampled heights, in contact or not; after the particle comes to rest its oscillation on
    // the spring keeps producing "apexes" at the resting height.
    VelocitySignChange
  };

  ApexProbe(std::size_t particle, Vec3 up, Rule rule, std::size_t max_bounces)
      : particle_(particle), up_(up.normalized()), rule_(rule), max_bounces_(max_bounces) {}

  // Call with the state at the start, then after every step.
  void observe(const Particles& p) {
    const double h = up_.dot(p.position[particle_]);
    const double v = up_.dot(p.velocity[particle_]);
    const bool touching = p.contacts[particle_] > 0;
    if (started_) {
      if (rule_ == Rule::VelocitySignChange) {
        if (previous_v_ > 0.0 && v <= 0.0)
          record(std::max(h, previous_h_));
      } else {
        if (previous_touching_ && !touching) {
          in_flight_ = true;
          flight_max_ = h;
          flight_samples_ = 1;
        } else if (in_flight_ && touching) {
          record(flight_max_);
          in_flight_ = false;
        } else if (in_flight_) {
          flight_max_ = std::max(flight_max_, h);
          ++flight_samples_;
          // Past the apex of this flight: record it now rather than at landing.
          if (previous_v_ > 0.0 && v <= 0.0) {
            record(flight_samples_ >= 3 ? vertex(h_before_, previous_h_, h) : flight_max_);
            in_flight_ = false;
          }
        }
      }
    }
    started_ = true;
    h_before_ = previous_h_;
    previous_h_ = h;
    previous_v_ = v;
    previous_touching_ = touching;
  }

  bool done() const { return apexes_.size() >= max_bounces_; }
  const std::vector<double>& apex_heights() const { return apexes_; }

private:
  // Top of the parabola through three heights at equal steps (never below their highest).
  static double vertex(double z0, double z1, double z2) {
    const double a = 0.5 * (z2 + z0) - z1, b = 0.5 * (z2 - z0);
    if (!(a < 0.0))
      return std::max({z0, z1, z2});
    return std::max(z1 - b * b / (4.0 * a), std::max({z0, z1, z2}));
  }

  void record(double h) {
    if (apexes_.size() < max_bounces_)
      apexes_.push_back(h);
  }

  std::size_t particle_;
  Vec3 up_;
  Rule rule_;
  std::size_t max_bounces_;
  std::vector<double> apexes_;
  bool started_ = false, in_flight_ = false, previous_touching_ = false;
  double previous_h_ = 0.0, previous_v_ = 0.0, flight_max_ = 0.0, h_before_ = 0.0;
  int flight_samples_ = 0;
};

} // namespace vdem

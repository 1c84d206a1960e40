#pragma once
// Records the apex heights of one particle's bounces (height measured against gravity).
#include "core/particles.hpp"

#include <algorithm>
#include <cstddef>
#include <vector>

namespace vdem {

class ApexProbe {
public:
  enum class Rule {
    // An apex is the highest sampled height of each free flight (between the end of one contact
    // and the start of the next, or the end of the run): only real bounces count.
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
        } else if (in_flight_ && touching) {
          record(flight_max_);
          in_flight_ = false;
        } else if (in_flight_) {
          flight_max_ = std::max(flight_max_, h);
          // Past the apex of this flight: record it now rather than at landing.
          if (previous_v_ > 0.0 && v <= 0.0) {
            record(flight_max_);
            in_flight_ = false;
          }
        }
      }
    }
    started_ = true;
    previous_h_ = h;
    previous_v_ = v;
    previous_touching_ = touching;
  }

  bool done() const { return apexes_.size() >= max_bounces_; }
  const std::vector<double>& apex_heights() const { return apexes_; }

private:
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
  double previous_h_ = 0.0, previous_v_ = 0.0, flight_max_ = 0.0;
};

} // namespace vdem

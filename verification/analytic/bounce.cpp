#include "analytic/bounce.hpp"

#include <cmath>
#include <numbers>
#include <stdexcept>

namespace vdem::analytic {

double hard_sphere_apex(double h0, double radius, double e_n, int k) {
  return (h0 - radius) * std::pow(e_n, 2 * k) + radius;
}

double resting_height(const WallContact& c, double radius) {
  return radius - c.mass * c.g / c.k_n;
}

ContactOutcome exact_wall_contact(const WallContact& c, double v_in) {
  if (!(v_in > 0.0))
    throw std::invalid_argument("exact_wall_contact: impact speed must be > 0");
  const double m = c.mass;
  const double eta = damping_from_restitution(c.e_n, m, c.k_n);
  const double w0sq = c.k_n / m;
  const double beta = eta / (2.0 * m);
  const double wd = std::sqrt(w0sq - beta * beta);
  const double A = -c.g / w0sq;
  const double B = (v_in + beta * A) / wd;
  const auto overlap = [&](double t) {
    return c.g / w0sq + std::exp(-beta * t) * (A * std::cos(wd * t) + B * std::sin(wd * t));
  };
  const auto rate = [&](double t) {
    const double s = std::sin(wd * t), co = std::cos(wd * t);
    return std::exp(-beta * t) * ((wd * B - beta * A) * co - (beta * B + wd * A) * s);
  };
  // The force stops acting where this changes sign from + to -.
  const auto end_function = [&](double t) {
    return c.end == EndOfContact::Pull ? overlap(t) : c.k_n * overlap(t) + eta * rate(t);
  };

  // The envelope decays, so if the first damped period holds no sign change none follows.
  // 4096 samples a period: a bounce whose whole separation fits between two samples is lost.
  const double period = 2.0 * std::numbers::pi / wd;
  const int samples = 4096;
  ContactOutcome out{false, 0.0, 0.0, 0.0, 0.0};
  double t_prev = 0.0;
  for (int i = 1; i <= samples; ++i) {
    const double t = period * i / samples;
    out.max_overlap = std::max(out.max_overlap, overlap(t));
    if (end_function(t) <= 0.0) {
      double lo = t_prev, hi = t;
      for (int it = 0; it < 200 && hi - lo > 0.0; ++it) {
        const double mid = 0.5 * (lo + hi);
        if (mid <= lo || mid >= hi)
          break;
        (end_function(mid) > 0.0 ? lo : hi) = mid;
      }
      out.duration = 0.5 * (lo + hi);
      out.overlap_end = c.end == EndOfContact::Pull ? 0.0 : overlap(out.duration);
      out.speed_out = -rate(out.duration);
      // Clamped: after release the particle flies freely while still overlapping; it leaves
      // only if it can climb the remaining overlap against gravity.
      out.separates =
          out.speed_out > 0.0 && out.speed_out * out.speed_out > 2.0 * c.g * out.overlap_end;
      return out;
    }
    t_prev = t;
  }
  return out;
}

BounceSeries exact_bounces(const WallContact& c, double radius, double h0, int max_bounces) {
  if (!(c.g > 0.0))
    throw std::invalid_argument("exact_bounces: needs gravity g > 0");
  BounceSeries s;
  double v_in = std::sqrt(2.0 * c.g * (h0 - radius));
  for (int k = 1; k <= max_bounces; ++k) {
    const ContactOutcome o = exact_wall_contact(c, v_in);
    s.impact_speed.push_back(v_in);
    s.contact_time.push_back(o.duration);
    if (!o.separates) {
      s.came_to_rest = true;
      break;
    }
    const double apex = radius - o.overlap_end + o.speed_out * o.speed_out / (2.0 * c.g);
    s.apex.push_back(apex);
    v_in = std::sqrt(2.0 * c.g * (apex - radius));
  }
  return s;
}

} // namespace vdem::analytic

#pragma once
// When a step counts as having reached a time: the one rule for end_time (Engine::run) and for
// every_time outputs (OutputSchedule). A step "reaches" a time t when its own time is at or past
// t, where "at" allows a relative rounding tolerance: 1e-9 of a step, or 1e-9 of the span being
// measured when that is larger. Step times are t0 + n * dt (not sums), so their rounding is a few
// ulps; the wider 1e-9 lets a caller ask for n * dt * (1 + 1e-12) and get exactly n steps.
#include <algorithm>
#include <cmath>

namespace vdem {

inline constexpr double kTimeReachedTolerance = 1e-9;

// How far before t (measured over a span from the run's origin) a step may be and still count
// as at t.
inline double time_reached_slack(double span, double dt) {
  return kTimeReachedTolerance * std::max(dt, std::abs(span));
}

// The number of steps of dt from t0 that first reach t_end: the smallest n with
// t0 + n * dt >= t_end up to the tolerance; 0 when t_end is not past t0.
inline long steps_to_reach(double t0, double t_end, double dt) {
  const double x = (t_end - t0) / dt;
  const double n = std::ceil(x - kTimeReachedTolerance * std::max(1.0, std::abs(x)));
  if (!(n > 0.0))
    return 0;
  // A span of more than 2^62 steps cannot be run; clamp rather than overflow the conversion.
  return n < 0x1p62 ? static_cast<long>(n) : static_cast<long>(0x1p62);
}

} // namespace vdem

#pragma once
// What the integrators advance, seen the same way by the per-particle stages, the engine's fused
// pass and event_rk4: kinematic blocks, each a value and its rate.
//  - Translation: position x, its rate the velocity v, whose rate is the acceleration a.
//  - Rotation (only where the contact model exerts torques): the angular velocity omega, whose
//    rate is the angular acceleration alpha. A sphere's orientation never enters its contacts,
//    so rotation has no value to drift.
// The classic schemes are written once per block kind (a Block template parameter); event_rk4
// sees the state in first-order form, y' = f(y), as a list of (value, rate) arrays.
#include "base/particles.hpp"

#include <array>
#include <cstddef>
#include <vector>

namespace vdem {

enum class Block { Translation, Rotation };

// One first-order pair y' = f of the whole state: the value array and the array of its rates.
struct OdePair {
  std::vector<Vec3>* value;
  std::vector<Vec3>* rate;
  bool rate_is_a_value = false; // the rate is another pair's value (x' = v): saved with it
};

// The state of p as first-order pairs: (x, v), (v, a), and (omega, alpha) when p rotates.
struct OdeState {
  std::array<OdePair, 3> pairs;
  std::size_t count;
  std::size_t size() const { return count; }
  OdePair& operator[](std::size_t b) { return pairs[b]; }
};
inline OdeState ode_pairs(Particles& p) {
  OdeState s{{{{&p.position, &p.velocity, true}, {&p.velocity, &p.acceleration}, {}}}, 2};
  if (p.rotates())
    s.pairs[s.count++] = {&p.angular_velocity, &p.angular_acceleration};
  return s;
}

} // namespace vdem

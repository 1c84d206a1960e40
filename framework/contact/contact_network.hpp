#pragma once
// The contact network at one state, as plain data: every touching contact with where it acts and
// what it exerts, for output (io/vtk_output.hpp writes it as lines and vertices for ParaView).
// ForceField::contact_network fills it without changing the force field: each contact is
// evaluated on a copy of its history with no step taken (dt = 0), so a run that writes its
// network takes the steps of one that does not, to the last bit.
#include "base/particles.hpp"

#include <cstdint>
#include <vector>

namespace vdem {

struct ContactRecord {
  std::uint32_t i = 0;         // slot of particle i (the contact's force is the force on i)
  std::uint32_t j = 0;         // slot of particle j; for a wall contact, the wall's index
  Vec3 point = Vec3::Zero();   // contact point, m: r_i - overlap/2 from i's centre along -normal
  Vec3 normal = Vec3::UnitZ(); // unit, from j (or the wall) to i
  double normal_force = 0.0;   // N, signed: > 0 repulsive (the law's normal force on i)
  Vec3 tangential_force =
      Vec3::Zero();     // N, on i, in the tangent plane (zero for a frictionless model)
  double overlap = 0.0; // m, > 0
  bool sliding = false; // the tangential law reached its Coulomb limit (false: sticks or none)
  // The whole force on i from its partner, N; j gets its opposite.
  Vec3 force() const { return normal_force * normal + tangential_force; }
};

struct ContactNetwork {
  std::vector<ContactRecord> pairs; // particle-particle, each pair once
  std::vector<ContactRecord> walls; // particle-wall (j = wall index)
  void clear() {
    pairs.clear();
    walls.clear();
  }
};

} // namespace vdem

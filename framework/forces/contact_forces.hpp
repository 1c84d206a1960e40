#pragma once
// The contact loops, written once and templated on the normal law (HOOMD-style evaluator): the law
// is a small value type chosen once per run, so the loops hold no virtual call or lookup.
#include "core/particles.hpp"
#include "walls/plane.hpp"

#include <cmath>
#include <vector>

namespace vdem {

template <class Law, bool WithPairs> class ContactForces {
public:
  ContactForces(Law pair_law, Law wall_law, std::vector<PlaneWall> walls, Vec3 gravity)
      : pair_law_(pair_law), wall_law_(wall_law), walls_(std::move(walls)), gravity_(gravity) {}

  // Sets p.force (contacts only), p.acceleration (force / m + g) and p.contacts.
  void evaluate(Particles& p) {
    const std::size_t n = p.size();
    for (std::size_t i = 0; i < n; ++i) {
      p.force[i].setZero();
      p.contacts[i] = 0;
    }
    deepest_wall_overlap_ratio_ = 0.0;
    for (std::size_t i = 0; i < n; ++i) {
      const double r = p.radius[i];
      for (const PlaneWall& w : walls_) {
        const double delta = w.overlap(p.position[i], r);
        if (delta <= 0.0)
          continue;
        const double rate = -w.normal.dot(p.velocity[i]);
        p.force[i] += wall_law_.force(delta, rate, p.mass[i]) * w.normal;
        ++p.contacts[i];
        deepest_wall_overlap_ratio_ = std::max(deepest_wall_overlap_ratio_, delta / r);
      }
    }
    if constexpr (WithPairs) {
      // All pairs: the reference search, fine for the few particles of the first cases.
      for (std::size_t i = 0; i < n; ++i) {
        for (std::size_t j = i + 1; j < n; ++j) {
          const Vec3 d = p.position[i] - p.position[j];
          const double reach = p.radius[i] + p.radius[j];
          const double dist2 = d.squaredNorm();
          if (dist2 >= reach * reach)
            continue;
          const double dist = std::sqrt(dist2);
          const Vec3 nrm = d / dist;
          const double delta = reach - dist;
          const double rate = -(p.velocity[i] - p.velocity[j]).dot(nrm);
          const double m_eff = p.mass[i] * p.mass[j] / (p.mass[i] + p.mass[j]);
          const Vec3 f = pair_law_.force(delta, rate, m_eff) * nrm;
          p.force[i] += f; // computed once, applied to both: Newton's third law holds exactly
          p.force[j] -= f;
          ++p.contacts[i];
          ++p.contacts[j];
        }
      }
    }
    for (std::size_t i = 0; i < n; ++i)
      p.acceleration[i] = p.force[i] * p.inv_mass[i] + gravity_;
  }

  // Largest wall overlap / radius at the last evaluation; >= 1 means a centre crossed a wall.
  double deepest_wall_overlap_ratio() const { return deepest_wall_overlap_ratio_; }
  const std::vector<PlaneWall>& walls() const { return walls_; }
  const Vec3& gravity() const { return gravity_; }
  const Law& wall_law() const { return wall_law_; }
  const Law& pair_law() const { return pair_law_; }

private:
  Law pair_law_;
  Law wall_law_;
  std::vector<PlaneWall> walls_;
  Vec3 gravity_;
  double deepest_wall_overlap_ratio_ = 0.0;
};

} // namespace vdem

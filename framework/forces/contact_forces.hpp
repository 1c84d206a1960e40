#pragma once
// The contact loops, written once and templated on the normal law (HOOMD-style evaluator) and on
// the neighbour search: both are chosen once per run, so the loops hold no virtual call, lookup
// or string compare. Each pair's force is computed once and applied to both particles.
#include "core/particles.hpp"
#include "integrators/integrators.hpp"
#include "neighbor/neighbor_search.hpp"
#include "walls/plane.hpp"

#include <cmath>
#include <cstdint>
#include <limits>
#include <vector>

#ifdef _OPENMP
#include <omp.h>
#endif

namespace vdem {

template <class Law, class Search> class ContactForces {
public:
  ContactForces(Law pair_law, Law wall_law, std::vector<PlaneWall> walls, Vec3 gravity,
                Search search = {}, int threads = 1)
      : pair_law_(std::move(pair_law)), wall_law_(std::move(wall_law)), walls_(std::move(walls)),
        planes_(planes_of(walls_)), gravity_(gravity), search_(std::move(search)),
        threads_(threads < 1 ? 1 : threads) {
    for (const Plane& w : planes_)
      max_abs_offset_ = std::max(max_abs_offset_, std::abs(w.offset));
  }

  // Sets p.force (contacts only), p.acceleration (force / m + g) and p.contacts.
  void evaluate(Particles& p) {
    const std::size_t n = p.size();
    deepest_wall_overlap_ratio_ = 0.0;
    if constexpr (Search::has_pairs) {
      for_each_index(n, [&](std::size_t i) {
        p.force[i].setZero();
        p.contacts[i] = 0;
      });
      if (!frozen_ && search_.update(p))
        rebuild_wall_candidates(p, search_.skin());
      for (std::size_t k = 0; k < wall_candidates_.size(); ++k)
        wall_contact(p, wall_candidates_[k].particle, planes_[wall_candidates_[k].wall], k);
      pair_contacts(p);
      for_each_index(
          n, [&](std::size_t i) { p.acceleration[i] = p.force[i] * p.inv_mass[i] + gravity_; });
    } else if (frozen_) {
      for (std::size_t i = 0; i < n; ++i) {
        p.force[i].setZero();
        p.contacts[i] = 0;
        for (std::size_t w = 0; w < planes_.size(); ++w)
          wall_contact(p, i, planes_[w], i * planes_.size() + w);
        p.acceleration[i] = p.force[i] * p.inv_mass[i] + gravity_;
      }
    } else {
      walls_only(p);
    }
  }

  // For event-locating integrators: freeze() fixes which contacts act, those touching now. While
  // frozen, each of them acts with its law continued smoothly past zero overlap and no other
  // does, so forces are smooth in the state; changed() says whether the set of touching contacts
  // at the current state differs from the frozen one (a contact began or ended).
  void freeze(const Particles& p) {
    // The lists are brought up to date here, since no frozen evaluation touches them.
    if constexpr (Search::has_pairs)
      if (search_.update(p))
        rebuild_wall_candidates(p, search_.skin());
    touching(p, wall_active_, pair_active_);
    frozen_ = true;
  }
  void unfreeze() { frozen_ = false; }
  bool changed(const Particles& p) const {
    touching(p, wall_now_, pair_now_);
    return wall_now_ != wall_active_ || pair_now_ != pair_active_;
  }

  // Without pair contacts each particle's forces depend on its own state only, so a step can
  // be taken particle by particle (Engine's fused pass): begin_particle_pass, then
  // particle_acceleration for each particle in any order, then end_particle_pass.
  static constexpr bool per_particle = !Search::has_pairs;
  void begin_particle_pass(const Particles& p) {
    if (clearance2_.size() != p.size()) {
      clearance2_.assign(p.size(), -1.0); // measure on first use
      measured_at_.assign(p.size(), Vec3::Zero());
    }
  }
  // The acceleration of particle i at its state, which the caller has stored in p.position[i]
  // and p.velocity[i] and passes in x (= p.position[i]) as well, so the common case needs no
  // load of it; its walls' forces and contact count are written to p.force[i], p.contacts[i];
  // deepest is raised to its largest overlap / radius.
  // A particle that has moved less than its clearance (its smallest gap to any wall when last
  // measured, less a rounding margin) since that measurement cannot touch a wall: its walls are
  // skipped, and its force is exactly what the full loop would give (zero). A unit normal means
  // a signed distance changes by at most the distance moved.
  Vec3 particle_acceleration(Particles& p, std::size_t i, const Vec3& x, double& deepest) {
    if ((x - measured_at_[i]).squaredNorm() < clearance2_[i]) [[likely]] {
      p.force[i].setZero();
      p.contacts[i] = 0;
      return gravity_;
    }
    return wall_pass(p, i, deepest);
  }
  void end_particle_pass(double deepest) { deepest_wall_overlap_ratio_ = deepest; }

private:
  // Every wall against particle i, and a new clearance; kept out of line, and reading the state
  // from p, so that the skip test above inlines into the step with the state in registers.
  [[gnu::noinline]] Vec3 wall_pass(Particles& p, std::size_t i, double& deepest) {
    const Vec3 x = p.position[i], v = p.velocity[i];
    const double r = p.radius[i];
    Vec3 f = Vec3::Zero();
    int contacts = 0;
    double gap = std::numeric_limits<double>::infinity();
    for (const Plane& w : planes_) {
      const double delta = overlap(w, x, r);
      gap = std::min(gap, -delta);
      if (delta > 0.0) {
        const double rate = -w.normal.dot(v);
        f += wall_law_.force(delta, rate, p.mass[i], r, p.material[i], 0) * w.normal;
        ++contacts;
        deepest = std::max(deepest, delta / r);
      }
    }
    // The overlap formula's rounding is below 1e-15 of the magnitudes in it.
    const double clearance = gap - 1e-12 * (r + max_abs_offset_ + x.cwiseAbs().sum());
    measured_at_[i] = x;
    clearance2_[i] = clearance > 0.0 ? clearance * clearance : -1.0;
    p.force[i] = f;
    p.contacts[i] = contacts;
    return f * p.inv_mass[i] + gravity_;
  }

public:
  // Largest wall overlap / radius at the last evaluation; >= 1 means a centre crossed a wall.
  double deepest_wall_overlap_ratio() const { return deepest_wall_overlap_ratio_; }
  const std::vector<PlaneWall>& walls() const { return walls_; }
  const Vec3& gravity() const { return gravity_; }
  const Law& wall_law() const { return wall_law_; }
  const Law& pair_law() const { return pair_law_; }
  const Search& search() const { return search_; }
  int threads() const { return threads_; }

private:
  // A wall as the loops use it: 32 bytes, signed distance = normal . x - offset.
  struct Plane {
    Vec3 normal;
    double offset;
  };
  // The one formula the contact loops use for a wall overlap (force, skip, candidates, touching
  // set), so their tests of a contact agree to the last bit.
  static double overlap(const Plane& w, const Vec3& x, double r) {
    return r + w.offset - w.normal.dot(x);
  }
  static std::vector<Plane> planes_of(const std::vector<PlaneWall>& walls) {
    std::vector<Plane> planes;
    for (const PlaneWall& w : walls)
      planes.push_back({w.normal, w.normal.dot(w.point)});
    return planes;
  }

  // No pair contacts: one pass per particle over the walls, which also sets the acceleration.
  void walls_only(Particles& p) {
    begin_particle_pass(p);
    double deepest = 0.0;
    for (std::size_t i = 0; i < p.size(); ++i)
      p.acceleration[i] = particle_acceleration(p, i, p.position[i], deepest);
    end_particle_pass(deepest);
  }

  struct WallCandidate {
    std::uint32_t particle, wall;
  };

  // Which wall contacts (by index) and pair-list entries touch at this state.
  void touching(const Particles& p, std::vector<std::uint8_t>& walls,
                std::vector<std::uint8_t>& pairs) const {
    walls.clear();
    pairs.clear();
    if constexpr (Search::has_pairs) {
      for (const WallCandidate& c : wall_candidates_)
        walls.push_back(overlap(planes_[c.wall], p.position[c.particle], p.radius[c.particle]) >
                        0.0);
      const HalfList& list = search_.pairs();
      for (std::size_t i = 0; i + 1 < list.offsets.size(); ++i)
        for (std::uint32_t k = list.offsets[i]; k < list.offsets[i + 1]; ++k) {
          const std::uint32_t j = list.neighbors[k];
          const double reach = p.radius[i] + p.radius[j];
          pairs.push_back((p.position[i] - p.position[j]).squaredNorm() < reach * reach);
        }
    } else {
      for (std::size_t i = 0; i < p.size(); ++i)
        for (const Plane& w : planes_)
          walls.push_back(overlap(w, p.position[i], p.radius[i]) > 0.0);
    }
  }

  // The overlap a frozen contact acts with: continued below zero where the law allows it.
  static double acting_overlap(double delta) {
    return Law::continues_below_zero ? delta : std::max(delta, 0.0);
  }

  void wall_contact(Particles& p, std::size_t i, const Plane& w, std::size_t index) {
    const double r = p.radius[i];
    double delta = overlap(w, p.position[i], r);
    if (frozen_) {
      if (!wall_active_[index])
        return;
      delta = acting_overlap(delta);
    } else if (delta <= 0.0) {
      return;
    }
    const double rate = -w.normal.dot(p.velocity[i]);
    p.force[i] += wall_law_.force(delta, rate, p.mass[i], r, p.material[i], 0) * w.normal;
    ++p.contacts[i];
    deepest_wall_overlap_ratio_ = std::max(deepest_wall_overlap_ratio_, delta / r);
  }

  // Walls a particle may touch before the next rebuild: within radius + skin.
  void rebuild_wall_candidates(const Particles& p, double skin) {
    wall_candidates_.clear();
    for (std::size_t i = 0; i < p.size(); ++i)
      for (std::size_t k = 0; k < walls_.size(); ++k)
        if (overlap(planes_[k], p.position[i], p.radius[i]) > -skin)
          wall_candidates_.push_back(
              {static_cast<std::uint32_t>(i), static_cast<std::uint32_t>(k)});
  }

  // Row i of the half list: forces between i and its partners j > i. Forces on j below
  // `direct_end` go straight into (f, c); the others are queued in `ghosts` for later.
  struct Ghost {
    std::uint32_t j;
    Vec3 f;
  };
  void pair_row(const Particles& p, std::size_t i, const HalfList& list, Vec3* f, int* c,
                std::size_t direct_end, std::vector<Ghost>* ghosts) const {
    const Vec3 xi = p.position[i], vi = p.velocity[i];
    const double ri = p.radius[i], mi = p.mass[i];
    const int ai = p.material[i];
    for (std::uint32_t k = list.offsets[i]; k < list.offsets[i + 1]; ++k) {
      const std::uint32_t j = list.neighbors[k];
      const Vec3 d = xi - p.position[j];
      const double reach = ri + p.radius[j];
      const double dist2 = d.squaredNorm();
      if (frozen_ ? !pair_active_[k] : dist2 >= reach * reach)
        continue;
      const double dist = std::sqrt(dist2);
      const Vec3 nrm = d / dist;
      const double delta = frozen_ ? acting_overlap(reach - dist) : reach - dist;
      const double rate = -(vi - p.velocity[j]).dot(nrm);
      const double mj = p.mass[j], rj = p.radius[j];
      const Vec3 fij = pair_law_.force(delta, rate, mi * mj / (mi + mj), ri * rj / (ri + rj), ai,
                                       p.material[j]) *
                       nrm;
      f[i] += fij;
      ++c[i];
      if (j < direct_end) {
        f[j] -= fij;
        ++c[j];
      } else {
        ghosts->push_back({j, -fij});
      }
    }
  }

  void pair_contacts(Particles& p) {
    const HalfList& list = search_.pairs();
    const std::size_t n = p.size();
#ifdef _OPENMP
    // Threads take contiguous blocks of rows. Since j > i, a thread's forces on particles past
    // its block are the only ones another thread could also touch: those are queued and added
    // after the loop, in thread order. So a run is repeatable, and equals one thread's up to
    // the order of a few sums.
    if (threads_ > 1 && n >= kParallelMinParticles) {
      ghosts_.resize(static_cast<std::size_t>(threads_));
#pragma omp parallel num_threads(threads_)
      {
        const auto t = static_cast<std::size_t>(omp_get_thread_num());
        const auto nt = static_cast<std::size_t>(omp_get_num_threads());
        const std::size_t begin = n * t / nt, end = n * (t + 1) / nt;
        std::vector<Ghost>& g = ghosts_[t];
        g.clear();
        for (std::size_t i = begin; i < end; ++i)
          pair_row(p, i, list, p.force.data(), p.contacts.data(), end, &g);
      }
      for (const std::vector<Ghost>& g : ghosts_)
        for (const Ghost& h : g) {
          p.force[h.j] += h.f;
          ++p.contacts[h.j];
        }
      return;
    }
#endif
    for (std::size_t i = 0; i < n; ++i)
      pair_row(p, i, list, p.force.data(), p.contacts.data(), n, nullptr);
  }

  Law pair_law_;
  Law wall_law_;
  std::vector<PlaneWall> walls_;
  std::vector<Plane> planes_; // walls_, compact
  double max_abs_offset_ = 0.0;
  std::vector<Vec3> measured_at_;  // particle_acceleration: where each clearance was measured
  std::vector<double> clearance2_; // and its square, m^2 (negative: measure at the next step)
  Vec3 gravity_;
  Search search_;
  int threads_;
  std::vector<WallCandidate> wall_candidates_;
  std::vector<std::vector<Ghost>> ghosts_;
  bool frozen_ = false;
  std::vector<std::uint8_t> wall_active_, pair_active_;   // the frozen set
  mutable std::vector<std::uint8_t> wall_now_, pair_now_; // scratch for changed()
  double deepest_wall_overlap_ratio_ = 0.0;
};

} // namespace vdem

#pragma once
// The contact loops. ForceField is what the engine sees of the forces: one virtual call per
// force evaluation (or per particle near a wall, in the fused pass), never per contact.
// ContactForces<Model> implements it for one contact model (contact/contact_law.hpp): the
// particle-wall and particle-particle loops are written once, and the model's laws are inlined
// into them. The neighbour search is asked once per evaluation to bring its half list up to
// date; the loop walks the list whichever search built it. A model with per-contact history
// keeps it in ContactHistory tables keyed by particle ids; a frictionless one keeps none.
#include "base/parallel.hpp"
#include "base/particles.hpp"
#include "contact/contact_history.hpp"
#include "contact/contact_law.hpp"
#include "contact/contact_network.hpp"
#include "neighbor/neighbor_search.hpp"
#include "walls/cylinder.hpp"
#include "walls/plane.hpp"
#include "walls/triangle_mesh.hpp"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <limits>
#include <memory>
#include <stdexcept>
#include <string>
#include <type_traits>
#include <vector>

#ifdef _OPENMP
#include <omp.h>
#endif

namespace vdem {

// The contacts' share of a run's energy balance (doc/physics.md section 15), kept only when a
// scene asks for it (enable_energy_accounting): what the springs hold and the dissipation powers
// at the last evaluation, and the energies the history springs lost since accounting began.
struct ContactEnergy {
  double stored = 0.0;     // J, every touching contact's springs at the last evaluated state
  double normal = 0.0;     // W, the normal dashpots (ContactDissipation::normal), summed
  double tangential = 0.0; // W, the tangential dashpots
  double rolling = 0.0;    // W, the rolling dashpots and constant torques
  double stiffness =
      0.0;              // W, the work of stiffnesses that follow the overlap (Mindlin, Hertz's k_r)
  double sliding = 0.0; // W, fed to the tangential springs (ContactDissipation::sliding)
  double rolling_slip = 0.0;      // W, fed to the rolling springs
  double boundary = 0.0;          // W, the power of moving wall surfaces on the particles
  double stored_tangential = 0.0; // J, the tangential springs' part of `stored`
  double stored_rolling = 0.0;    // J, the rolling springs' part
  void add(const ContactResult& c) {
    stored += c.stored_energy;
    stored_tangential += c.stored_tangential;
    stored_rolling += c.stored_rolling;
    normal += c.dissipated.normal;
    tangential += c.dissipated.tangential;
    rolling += c.dissipated.rolling;
    stiffness += c.dissipated.stiffness;
    sliding += c.dissipated.sliding;
    rolling_slip += c.dissipated.rolling_slip;
  }
};

class ForceField {
public:
  ForceField(std::vector<PlaneWall> walls, Vec3 gravity, std::unique_ptr<NeighborSearch> search,
             int threads)
      : walls_(std::move(walls)), gravity_(gravity), search_(std::move(search)),
        threads_(threads < 1 ? 1 : threads) {
    for (const PlaneWall& w : walls_) {
      planes_.push_back({w.normal, w.normal.dot(w.point)});
      max_abs_offset_ = std::max(max_abs_offset_, std::abs(planes_.back().offset));
      moving_ = moving_ || w.surface_velocity != Vec3::Zero();
      plates_ = plates_ || w.opening > 0.0;
      if (w.opening > 0.0) // a plate's distance rounds with its point and opening
        max_abs_offset_ = std::max(max_abs_offset_, w.point.cwiseAbs().sum() + w.opening);
      start_points_.push_back(w.point);
      note_motion(w.motion);
    }
    // The velocity in the plane only (its normal part would move the plane itself).
    for (const PlaneWall& w : walls_)
      surface_velocity_.push_back(w.surface_velocity - w.surface_velocity.dot(w.normal) * w.normal);
    wall_velocity_.assign(walls_.size(), Vec3::Zero());
  }
  virtual ~ForceField() = default;
  ForceField(const ForceField&) = delete;
  ForceField& operator=(const ForceField&) = delete;

  // Sets p.force (contacts only), p.acceleration (force / m + g) and p.contacts; where the
  // particles rotate, p.torque and p.angular_acceleration too.
  virtual void evaluate(Particles& p) = 0;

  // For event-locating integrators: freeze() fixes which contacts act, those touching now. While
  // frozen, each of them acts with its law continued smoothly past zero overlap and no other
  // does, so forces are smooth in the state; changed() says whether the set of touching contacts
  // at the current state differs from the frozen one (a contact began or ended).
  virtual void freeze(const Particles& p) = 0;
  void unfreeze(const Particles& p) {
    if (integrator_carries_history_) [[unlikely]]
      write_back_frozen_history(p);
    frozen_ = false;
  }
  virtual bool changed(const Particles& p) const = 0;

  // Every contact touching at the state p (the one last evaluated) into `out` (cleared first):
  // each evaluated on a copy of its history with no step taken (dt = 0), at p's positions and
  // velocities. Changes nothing, so a run that reports its network steps as one that does not.
  // Called only when an output asks for it: the contact loops know nothing of it.
  virtual void contact_network(const Particles& p, ContactNetwork& out) const = 0;

  // For event_rk4 with a tangential history (carry_history_in_integrator): the frozen
  // contacts' tangential displacements, one per list entry, as a first-order pair of the ODE
  // (value xi, rate v_t) that its RK4 stages advance; with a rolling law, a second block of as
  // many slots after it holds EPSD's spring (value m_k, rate -k_r w_r). While frozen, a stick ->
  // slip or slip -> stick switch of either also counts as changed(); the values are written
  // back to the ContactHistory tables at the next freeze() and at unfreeze(). An unfrozen
  // evaluation then advances no history (its step is 0): only the stages do.
  virtual void carry_history_in_integrator() {}
  bool integrator_carries_history() const { return integrator_carries_history_; }
  std::vector<Vec3>* frozen_history() { return &frozen_xi_; }
  std::vector<Vec3>* frozen_history_rate() { return &frozen_xi_rate_; }

  // Energy held by the normal springs of every touching contact at this state, J.
  virtual double normal_contact_energy(const Particles& p) const = 0;
  // Whether the contact model exerts torques (then the particles must rotate).
  virtual bool exerts_torque() const = 0;
  virtual bool has_history() const = 0;

  // Energy accounting, opt-in: from the next evaluation on, each evaluation also sums the
  // contacts' energies (ContactEnergy). It takes other loops, chosen once per evaluation, and the
  // engine then takes no fused pass, so a scene that does not ask runs the loops it always ran.
  void enable_energy_accounting() { energy_ = true; }
  bool energy_accounting() const { return energy_; }
  const ContactEnergy& contact_energy() const { return energy_tally_; }

  // The per-contact history that carries over between steps, as plain tables (none for a model
  // without history), and back at a state p whose positions it was taken at: the lists are
  // rebuilt there and the states re-attached by key. Nothing else of a force field changes a
  // result: the wall clearances of the fused pass only skip particles whose force is exactly
  // zero, and are measured again on first use.
  virtual std::vector<HistoryTable> save_history() const = 0;
  // list_built_at (periodic boundaries, else empty): the positions the saved run's list was
  // built at, rebuilt there so that its rebuilds and wraps fall at the same steps.
  virtual void restore_history(const std::vector<HistoryTable>& tables, const Particles& p,
                               const std::vector<Vec3>& list_built_at = {}) = 0;

  // Without pair contacts each particle's forces depend on its own state only, so a step can
  // be taken particle by particle (Engine's fused pass): begin_particle_pass, then
  // particle_acceleration for each particle in any order, then end_particle_pass.
  bool per_particle() const { return !search_; }
  // Inlined into every step: a size test, with the sizing out of line.
  void begin_particle_pass(const Particles& p) {
    if (clearance2_.size() != p.size()) [[unlikely]]
      size_particle_pass(p);
  }
  // The acceleration of particle i at its state, which the caller has stored in p.position[i]
  // and p.velocity[i] and passes in x (= p.position[i]) as well, so the common case needs no
  // load of it; its walls' forces and contact count are written to p.force[i], p.contacts[i];
  // deepest is raised to its largest overlap / radius.
  // A particle that has moved less than its clearance (its smallest gap to any wall when last
  // measured, less a rounding margin) since that measurement cannot touch a wall: its walls are
  // skipped, and its force is exactly what the full loop would give (zero). A unit normal means
  // a signed distance changes by at most the distance moved.
  [[gnu::always_inline]] Vec3 particle_acceleration(Particles& p, std::size_t i, const Vec3& x,
                                                    double& deepest) {
    if ((x - measured_at_[i]).squaredNorm() < clearance2_[i]) [[likely]] {
      set_zero(p.force[i]);
      p.contacts[i] = 0;
      return gravity_;
    }
    return wall_pass(p, i, deepest);
  }
  void end_particle_pass(double deepest) { deepest_wall_overlap_ratio_ = deepest; }

  // Largest wall overlap / radius at the last evaluation; >= 1 means a centre crossed a wall.
  double deepest_wall_overlap_ratio() const { return deepest_wall_overlap_ratio_; }
  const std::vector<PlaneWall>& walls() const { return walls_; }
  // Cylinder walls (walls/cylinder.hpp), set before the first evaluation. Wall indices (contact
  // history keys, ContactNetwork::walls' j) run over the planes, then the cylinders.
  void set_cylinders(std::vector<CylinderWall> cylinders) {
    cylinders_ = std::move(cylinders);
    start_points_.resize(walls_.size());
    for (const CylinderWall& c : cylinders_) {
      max_abs_offset_ = std::max(max_abs_offset_, c.point.cwiseAbs().sum() + c.radius);
      moving_ = moving_ || c.angular_velocity != 0.0;
      start_points_.push_back(c.point);
      note_motion(c.motion);
    }
    wall_velocity_.assign(first_triangle(), Vec3::Zero());
    clearance2_.clear();
  }
  const std::vector<CylinderWall>& cylinders() const { return cylinders_; }
  // Triangle mesh walls (walls/triangle_mesh.hpp), set before the first evaluation: their
  // triangles' indices follow the cylinders'.
  void set_meshes(const std::vector<TriangleMesh>& meshes) {
    triangles_ = TriangleWalls(meshes);
    max_abs_offset_ = std::max(max_abs_offset_, 3.0 * triangles_.max_abs_coordinate());
    mesh_motion_.clear();
    for (const TriangleMesh& m : meshes)
      note_motion(m.motion);
    if (std::any_of(meshes.begin(), meshes.end(),
                    [](const TriangleMesh& m) { return m.motion.moves(); }))
      for (const TriangleMesh& m : meshes)
        mesh_motion_.push_back(m.motion);
    clearance2_.clear();
  }
  const TriangleWalls& triangles() const { return triangles_; }
  // The wall index of the first triangle.
  std::size_t first_triangle() const { return planes_.size() + cylinders_.size(); }
  std::size_t wall_count() const { return first_triangle() + triangles_.size(); }
  const Vec3& gravity() const { return gravity_; }

  // Walls that move (a motion, walls/motion.hpp) stand where they are at time t from now on:
  // the engine sets the time of each evaluation (a stage's, within a step) before it. Nothing
  // to do in a scene whose walls stand still.
  void set_time(double t) {
    if (geometry_moves_) [[unlikely]]
      move_walls(t);
  }
  // Whether some wall moves as a whole (not only its surface, as a belt's).
  bool walls_move() const { return geometry_moves_; }

  // Periodic boundaries (neighbor/periodic_box.hpp): pairs meet through the box's faces. The
  // particles are wrapped back into the box only where the pair list is rebuilt anyway, since
  // its image shifts hold for the positions they were found at: in the evaluation that
  // rebuilds it, or (a scene without pair contacts) after every step (Engine).
  void set_periodic(const PeriodicBox& box) {
    box_ = box;
    if (search_)
      search_->set_periodic(box);
  }
  const PeriodicBox& periodic() const { return box_; }
  // After a step (Engine, where the evaluations do not wrap): wrapped where the list is due for a
  // rebuild anyway, or every step without a list.
  [[gnu::noinline]] void wrap_if_due(Particles& p) {
    if (!search_) {
      box_.wrap_all(p);
      return;
    }
    if (search_->due(p, threads_) && box_.wrap_all(p))
      search_->invalidate();
  }
  std::vector<Vec3> periodic_list_built_at() const {
    return box_.any() && search_ && search_->skin() > 0.0 ? search_->built_at()
                                                          : std::vector<Vec3>{};
  }
  const NeighborSearch* search() const { return search_.get(); }
  // After particles left the run (an outlet; Particles::keep_only): the slots moved, so the
  // lists, the wall candidates and both histories are rebuilt at once for the particles as they
  // now stand (a contact network or an event_rk4 step may read them before any evaluation),
  // each history state following its contact by key; the fused pass's clearances are measured
  // again.
  virtual void particles_removed(Particles& p) = 0;
  int threads() const { return threads_; }

protected:
  // Every wall against particle i and a new clearance; sets p.force[i], p.contacts[i] (and the
  // torque where the particles rotate) and returns the acceleration. Out of line, and reading
  // the state from p, so that the skip test above inlines into the step.
  virtual Vec3 wall_pass(Particles& p, std::size_t i, double& deepest) = 0;
  virtual void prepare_wall_entries(const Particles& p) = 0;
  virtual void write_back_frozen_history(const Particles&) {}
  [[gnu::noinline]] void size_particle_pass(const Particles& p) {
    clearance2_.assign(p.size(), -1.0); // measure on first use
    measured_at_.assign(p.size(), Vec3::Zero());
    prepare_wall_entries(p);
  }

  // A wall as the loops use it: 32 bytes, signed distance = normal . x - offset.
  struct Plane {
    Vec3 normal;
    double offset;
  };
  // The one formula the contact loops use for a wall overlap (force, skip, candidates, touching
  // set), so their tests of a contact agree to the last bit.
  [[gnu::always_inline]] static double overlap(const Plane& w, const Vec3& x, double r) {
    return r + w.offset - w.normal.dot(x);
  }
  // Wall w (planes, then cylinders, then triangles) against a centre x: its overlap, its normal
  // into the domain, and the velocity of its surface at a contact point c (only where some wall
  // moves). Inlined: event_rk4's frozen loops and touching tests call them per wall at every
  // stage (out of line, DEM02 with event_rk4 took 1.15 times the instructions).
  // A triangle's overlap is the one its contact acts with: -infinity where a neighbour shadows it
  // (walls/triangle_mesh.hpp).
  [[gnu::always_inline]] double wall_overlap(std::size_t w, const Vec3& x, double r) const {
    const std::size_t np = planes_.size();
    if (w < np)
      return plates_ ? plane_overlap(w, x, r) : overlap(planes_[w], x, r);
    if (w < np + cylinders_.size())
      return cylinders_[w - np].overlap(x, r);
    return triangles_.overlap(w - np - cylinders_.size(), x, r);
  }
  // The same, but a triangle's as if it were alone: for what must see every wall in reach (the
  // candidate lists, the fused pass's clearances) and for a frozen contact continued through a
  // step.
  [[gnu::always_inline]] double wall_reach(std::size_t w, const Vec3& x, double r) const {
    const std::size_t nf = first_triangle();
    return w < nf ? wall_overlap(w, x, r) : triangles_.reach(w - nf, x, r);
  }
  [[gnu::always_inline]] Vec3 wall_normal(std::size_t w, const Vec3& x) const {
    const std::size_t np = planes_.size();
    if (w < np)
      return plates_ && walls_[w].opening > 0.0 ? walls_[w].normal_at(x) : planes_[w].normal;
    if (w < np + cylinders_.size())
      return cylinders_[w - np].normal(x);
    return triangles_.normal(w - np - cylinders_.size(), x);
  }
  // A plane's overlap where some plane is a plate (has an opening).
  [[gnu::always_inline]] double plane_overlap(std::size_t w, const Vec3& x, double r) const {
    return walls_[w].opening > 0.0 ? walls_[w].overlap(x, r) : overlap(planes_[w], x, r);
  }
  // The velocity at c of wall w's surface: its motion's, plus a belt's or a turning
  // cylinder's own (a mesh has none of its own).
  Vec3 wall_surface_velocity(std::size_t w, const Vec3& c) const {
    const std::size_t np = planes_.size();
    const Vec3 body = wall_body_velocity(w, c);
    if (w >= first_triangle())
      return body;
    return (w < np ? surface_velocity_[w] : cylinders_[w - np].surface_velocity(c)) + body;
  }
  // The velocity at x of wall w's motion (its geometry's, not a belt's surface's), m/s.
  Vec3 wall_body_velocity(std::size_t w, const Vec3& x) const {
    const std::size_t nf = first_triangle();
    if (w < nf)
      return wall_velocity_[w];
    return mesh_motion_.empty() ? Vec3::Zero()
                                : mesh_motion_[triangles_.mesh_of(w - nf)].velocity_at(x, time_);
  }
  // The angular velocity of wall w's surface (a turning cylinder's), rad/s: the rolling laws
  // take the particle's spin relative to it.
  Vec3 wall_spin(std::size_t w) const {
    const std::size_t np = planes_.size(), nf = first_triangle();
    if (w >= nf)
      return mesh_motion_.empty() ? Vec3::Zero()
                                  : mesh_motion_[triangles_.mesh_of(w - nf)].angular_velocity;
    return w < np ? Vec3::Zero()
                  : Vec3(cylinders_[w - np].angular_velocity * cylinders_[w - np].axis);
  }
  // The clearance after a wall pass over particle i at x with smallest gap `gap`; the overlap
  // formula's rounding is below 1e-15 of the magnitudes in it.
  // Where walls move, a gap closes without the particle moving: no clearance is kept.
  void set_clearance(std::size_t i, const Vec3& x, double r, double gap) {
    const double clearance = gap - 1e-12 * (r + max_abs_offset_ + x.cwiseAbs().sum());
    measured_at_[i] = x;
    clearance2_[i] = clearance > 0.0 && !geometry_moves_ ? clearance * clearance : -1.0;
  }

  // A motion's wall: the engine must pose it at each evaluation's time.
  void note_motion(const WallMotion& m) {
    if (!m.moves())
      return;
    geometry_moves_ = moving_ = true;
  }
  // set_time's work: each moving wall posed at t from its pose at t = 0, and its velocity.
  [[gnu::noinline]] void move_walls(double t) {
    time_ = t;
    for (std::size_t w = 0; w < walls_.size(); ++w)
      if (const WallMotion& m = walls_[w].motion; m.moves()) {
        walls_[w].point = start_points_[w] + m.displacement(t);
        planes_[w].offset = planes_[w].normal.dot(walls_[w].point);
        wall_velocity_[w] = m.translational_velocity(t);
      }
    for (std::size_t k = 0; k < cylinders_.size(); ++k)
      if (const WallMotion& m = cylinders_[k].motion; m.moves()) {
        cylinders_[k].point = start_points_[walls_.size() + k] + m.displacement(t);
        wall_velocity_[walls_.size() + k] = m.translational_velocity(t);
      }
    if (!mesh_motion_.empty())
      triangles_.move_to(mesh_motion_, t);
  }
  // A bound on how far any point of a moving wall has moved between times t0 and t1, m: its
  // translation's net displacement, and a rotation's angle times the mesh's reach about its
  // centre (a chord is shorter than its arc).
  double wall_travel(double t0, double t1) const {
    double travel = 0.0;
    const auto add = [&](const WallMotion& m, double radius) {
      if (!m.moves())
        return;
      const double angle = m.angular_velocity.norm() * std::abs(t1 - t0);
      travel = std::max(travel, (m.displacement(t1) - m.displacement(t0)).norm() +
                                    std::min(angle, 2.0) * radius);
    };
    for (const PlaneWall& w : walls_)
      add(w.motion, 0.0);
    for (const CylinderWall& c : cylinders_)
      add(c.motion, 0.0);
    for (std::size_t m = 0; m < mesh_motion_.size(); ++m)
      add(mesh_motion_[m], triangles_.radius_about_center(m));
    return travel;
  }

  std::vector<PlaneWall> walls_;
  std::vector<Plane> planes_;          // walls_, compact
  std::vector<Vec3> surface_velocity_; // each plane's surface velocity, in its plane
  std::vector<CylinderWall> cylinders_;
  TriangleWalls triangles_;
  // Moving walls (a motion): the planes' and cylinders' points at t = 0, their translations'
  // velocities at time_ (zero for the others), the meshes' motions (empty if none moves).
  std::vector<Vec3> start_points_, wall_velocity_;
  std::vector<WallMotion> mesh_motion_;
  bool geometry_moves_ = false; // some wall has a motion
  double time_ = 0.0;           // the time the walls stand at (set_time)
  double built_time_ = 0.0;     // time_ where the wall candidates were last found
  // Whether any wall's surface moves: the contact loops test this, not each velocity.
  bool moving_ = false;
  bool plates_ = false; // whether any plane has an opening (PlaneWall::opening)
  double max_abs_offset_ = 0.0;
  Vec3 gravity_;
  std::unique_ptr<NeighborSearch> search_; // null: no pair contacts
  PeriodicBox box_;                        // no periodic axis unless set_periodic
  int threads_;
  std::vector<Vec3> measured_at_;  // particle_acceleration: where each clearance was measured
  std::vector<double> clearance2_; // and its square, m^2 (negative: measure at the next step)
  bool frozen_ = false;
  bool integrator_carries_history_ = false;
  std::vector<Vec3> frozen_xi_, frozen_xi_rate_; // by slot: wall entries, then pair entries
  double deepest_wall_overlap_ratio_ = 0.0;
  bool energy_ = false;
  ContactEnergy energy_tally_;
};

template <class Model> class ContactForces final : public ForceField {
public:
  using model_type = Model;
  using State = typename Model::State;
  // Whether event_rk4 can carry this model's history (it has a tangential law).
  // The members only a model with a tangential history has are member templates constrained on
  // it: an explicit instantiation of the class (simulation.cpp) then leaves them out for the
  // others, which clang 14 does not do for a constrained non-template member.
  static constexpr bool kCarries = Model::carries_tangential_history;
  // With it, a rolling law's: EPSD's spring m_k as a second block of the frozen history.
  static constexpr bool kRolls = kCarries && Model::carries_rolling_history;

  // dt: the step, over which a model with history advances it at each evaluation.
  ContactForces(Model pair_model, Model wall_model, std::vector<PlaneWall> walls, Vec3 gravity,
                std::unique_ptr<NeighborSearch> search, int threads, double dt)
      : ForceField(std::move(walls), gravity, std::move(search), threads),
        pair_model_(std::move(pair_model)), wall_model_(std::move(wall_model)), dt_(dt) {}

  void evaluate(Particles& p) override {
    if (energy_) [[unlikely]] {
      evaluate_loops<true>(p);
      return;
    }
    evaluate_loops<false>(p);
  }

  // kE: also sum the contacts' energies into energy_tally_ (one tally per thread of the pair
  // loop, added in thread order, so a run is repeatable).
  template <bool kE> void evaluate_loops(Particles& p) {
    [[maybe_unused]] ContactEnergy tally;
    ContactEnergy* const t = kE ? &tally : nullptr;
    const std::size_t n = p.size();
    deepest_wall_overlap_ratio_ = 0.0;
    const bool rot = rotating(p);
    if (search_) {
      for_each_index(n, threads_, [&](std::size_t i) {
        set_zero(p.force[i]);
        p.contacts[i] = 0;
        if (rot)
          set_zero(p.torque[i]);
      });
      if (!frozen_) {
        if (box_.any()) [[unlikely]]
          refresh_lists_wrapping(p);
        else
          refresh_lists(p);
      }
      const std::size_t nf = first_triangle();
      for (std::size_t k = 0; k < wall_candidates_.size();) {
        if (wall_candidates_[k].wall < nf) [[likely]] {
          wall_contact<kE>(p, wall_candidates_[k].particle, wall_candidates_[k].wall, k, t);
          ++k;
          continue;
        }
        const std::size_t i = wall_candidates_[k].particle;
        k = gather_mesh_candidates(k);
        mesh_contacts<kE>(p, i, t);
      }
      pair_contacts<kE>(p, t);
      for_each_index(n, threads_, [&](std::size_t i) {
        p.acceleration[i] = p.force[i] * p.inv_mass[i] + gravity_;
        if (rot)
          p.angular_acceleration[i] = p.torque[i] * p.inv_inertia[i];
      });
    } else if (frozen_ || kE) { // with energies, this loop too: no fused pass
      if constexpr (kE)
        begin_particle_pass(p); // sizes the wall history
      for (std::size_t i = 0; i < n; ++i) {
        set_zero(p.force[i]);
        p.contacts[i] = 0;
        if (rot)
          set_zero(p.torque[i]);
        const std::size_t nw = wall_count(), nf = first_triangle();
        for (std::size_t w = 0; w < nf; ++w)
          wall_contact<kE>(p, i, w, i * nw + w, t);
        if (nw > nf) {
          mesh_.clear();
          for (std::size_t w = nf; w < nw; ++w)
            mesh_.push_back({i * nw + w, static_cast<std::uint32_t>(w - nf), 0.0, false});
          mesh_contacts<kE>(p, i, t);
        }
        p.acceleration[i] = p.force[i] * p.inv_mass[i] + gravity_;
        if (rot)
          p.angular_acceleration[i] = p.torque[i] * p.inv_inertia[i];
      }
    } else {
      begin_particle_pass(p);
      double deepest = 0.0;
      for (std::size_t i = 0; i < n; ++i)
        p.acceleration[i] = particle_acceleration(p, i, p.position[i], deepest);
      end_particle_pass(deepest);
    }
    if constexpr (kE)
      energy_tally_ = tally;
  }

  void freeze(const Particles& p) override {
    if constexpr (kCarries)
      if (integrator_carries_history_ && frozen_)
        write_back_frozen_history(p); // the substep before this one
    // The lists are brought up to date here, since no frozen evaluation touches them.
    if (search_)
      refresh_lists(p);
    touching(p, wall_active_, pair_active_);
    frozen_ = true;
    if constexpr (kCarries)
      if (integrator_carries_history_)
        load_frozen_history(p);
  }
  bool changed(const Particles& p) const override {
    touching(p, wall_now_, pair_now_);
    if (wall_now_ != wall_active_ || pair_now_ != pair_active_)
      return true;
    if constexpr (kCarries)
      if (integrator_carries_history_)
        return mode_changed(p);
    return false;
  }

  void carry_history_in_integrator() override {
    if constexpr (kCarries) {
      integrator_carries_history_ = true;
      step_ = dt_;
      dt_ = 0.0; // unfrozen evaluations advance no history: event_rk4's stages do
    }
  }

  double normal_contact_energy(const Particles& p) const override {
    double e = 0.0;
    for (std::size_t i = 0; i < p.size(); ++i)
      for (std::size_t w = 0; w < wall_count(); ++w)
        if (const double d = wall_overlap(w, p.position[i], p.radius[i]); d > 0.0)
          e += wall_model_.normal.stored_energy(d, wall_pair(p, i));
    if (search_) {
      HalfList list;
      CellGrid grid;
      build_half_list(p, 0.0, grid, list, box_);
      for (std::size_t i = 0; i < p.size(); ++i)
        for (std::uint32_t k = list.offsets[i]; k < list.offsets[i + 1]; ++k) {
          const std::uint32_t j = list.neighbors[k];
          const double d = p.radius[i] + p.radius[j] - separation(p, i, j).norm();
          if (d > 0.0)
            e += pair_model_.normal.stored_energy(d, particle_pair(p, i, j));
        }
    }
    return e;
  }
  // Cold: written for output frames only, it is compiled for size, so that it takes nothing
  // from the inlining budget of the contact loops in the same translation unit.
  [[gnu::cold]] void contact_network(const Particles& p, ContactNetwork& out) const override {
    out.clear();
    // Wall contacts: the candidates with a search, else every particle slot x wall; the entry k
    // is the history's either way.
    const auto wall = [&](std::size_t i, std::size_t w, std::size_t k) {
      const double delta = wall_overlap(w, p.position[i], p.radius[i]);
      if (!(delta > 0.0))
        return;
      out.walls.push_back(report(wall_model_, wall_geometry(p, i, w, delta),
                                 stored_state(wall_history_, k), p.position[i], i, w));
    };
    if (search_) {
      for (std::size_t k = 0; k < wall_candidates_.size(); ++k)
        wall(wall_candidates_[k].particle, wall_candidates_[k].wall, k);
      const HalfList& list = search_->pairs();
      for (std::size_t i = 0; i + 1 < list.offsets.size(); ++i)
        for (std::uint32_t k = list.offsets[i]; k < list.offsets[i + 1]; ++k) {
          const std::uint32_t j = list.neighbors[k];
          const Vec3 d = separation(p, i, j);
          const double reach = p.radius[i] + p.radius[j];
          const double dist2 = d.squaredNorm();
          if (dist2 >= reach * reach) // the loop's own test of a touching pair
            continue;
          const double dist = std::sqrt(dist2);
          out.pairs.push_back(report(pair_model_, pair_geometry(p, i, j, d, dist, reach - dist),
                                     stored_state(pair_history_, k), p.position[i], i, j));
        }
    } else {
      const std::size_t nw = wall_count();
      for (std::size_t i = 0; i < p.size(); ++i)
        for (std::size_t w = 0; w < nw; ++w)
          wall(i, w, i * nw + w);
    }
  }

  bool exerts_torque() const override { return Model::exerts_torque; }
  bool has_history() const override { return Model::has_state; }

  std::vector<HistoryTable> save_history() const override {
    if constexpr (Model::has_state)
      return {pair_history_.save("pair"), wall_history_.save("wall")};
    else
      return {};
  }
  void restore_history(const std::vector<HistoryTable>& tables, const Particles& p,
                       const std::vector<Vec3>& list_built_at = {}) override {
    if constexpr (Model::has_state) {
      for (const char* name : {"pair", "wall"}) {
        const auto t = std::find_if(tables.begin(), tables.end(),
                                    [&](const HistoryTable& h) { return h.name == name; });
        if (t == tables.end())
          throw std::invalid_argument(std::string("no contact history table '") + name + "'");
        (t->name == "pair" ? pair_history_ : wall_history_).load(*t);
      }
    } else if (!tables.empty()) {
      throw std::invalid_argument("the contact model keeps no history, the state has " +
                                  std::to_string(tables.size()) + " tables of it");
    }
    // Rebuilt at the restored positions: rebind() carries each touching state to its new entry.
    if (search_) {
      if (!list_built_at.empty() && box_.any()) {
        search_->rebuild_at(p, list_built_at);
        after_rebuild(p);
      } else {
        search_->invalidate();
        refresh_lists(p);
      }
    }
    clearance2_.clear(); // measured again at the next fused pass
  }

  const Model& pair_model() const { return pair_model_; }
  const Model& wall_model() const { return wall_model_; }
  // The history of pair contacts (aligned with the search's half list) and of wall contacts
  // (aligned with the wall candidates, or particle slot x wall without a search).
  const ContactHistory<State>& pair_history() const { return pair_history_; }
  const ContactHistory<State>& wall_history() const { return wall_history_; }

private:
  static bool rotating(const Particles& p) {
    if constexpr (Model::exerts_torque)
      return p.rotates();
    else
      return false;
  }
  static PairProperties wall_pair(const Particles& p, std::size_t i) {
    return {p.mass[i], p.radius[i], p.material[i], 0};
  }
  // Where the list is about to be rebuilt: the particles back into the box first (an
  // event-locating scheme's frozen stages rebuild without this, from positions as they are).
  [[gnu::noinline]] void refresh_lists_wrapping(Particles& p) {
    if (geometry_moves_)
      invalidate_if_walls_moved();
    if (search_->update_wrapping(p, threads_))
      after_rebuild(p);
  }
  // x_i - x_j between the nearest images: for the loops outside the step (reports, event
  // tests), which have no list entry at hand. For a pair within reach the nearest image is the
  // one whose shift the list holds, so this equals the step's x_i - x_j - shift to the bit.
  Vec3 separation(const Particles& p, std::size_t i, std::size_t j) const {
    const Vec3 d = p.position[i] - p.position[j];
    return box_.any() ? Vec3(d - box_.image_shift(d)) : d;
  }
  static PairProperties particle_pair(const Particles& p, std::size_t i, std::size_t j) {
    const double ri = p.radius[i], rj = p.radius[j];
    return {p.reduced_mass(i, j), ri * rj / (ri + rj), p.material[i], p.material[j]};
  }

  // A copy of the history of entry k as stored (a contact not yet begun: a new one's).
  static State stored_state(const ContactHistory<State>& h, std::size_t k) {
    if constexpr (Model::has_state)
      if (k < h.size() && h.touching(k))
        return h.state(k);
    (void)h, (void)k;
    return State{};
  }
  // One contact of the network: the model evaluated on the copy `state` with no step taken.
  [[gnu::cold]] ContactRecord report(const Model& model, const ContactGeometry& g, State state,
                                     const Vec3& xi, std::size_t i, std::size_t j) const {
    const ContactReport c = model.template evaluate<false, false, ContactReport>(g, state, 0.0);
    ContactRecord r;
    r.i = static_cast<std::uint32_t>(i);
    r.j = static_cast<std::uint32_t>(j);
    r.point = xi - g.lever_i * g.normal;
    r.normal = g.normal;
    r.normal_force = c.normal_force;
    // Exactly zero without a tangential law (a difference could keep fn n's rounding).
    if constexpr (kTangential)
      r.tangential_force = c.force - c.normal_force * g.normal;
    r.overlap = g.overlap;
    r.sliding = c.sliding;
    return r;
  }

  // The overlap a frozen contact acts with: continued below zero where the law allows it.
  static double acting_overlap(double delta) {
    return Model::continues_below_zero ? delta : std::max(delta, 0.0);
  }

  // Whether the model has a tangential law. A wall's moving surface enters the relative
  // velocity only then: frictionless, a surface moving in its plane changes nothing, and the run
  // is the one on a wall at rest to the bit.
  static constexpr bool kTangential = !std::is_same_v<decltype(Model::tangential), NoTangential>;

  // The geometry of particle i against wall w at overlap delta. The contact point is taken in
  // the middle of the overlap, r - delta/2 from the centre; the relative velocity is taken
  // against the wall's surface (the wall itself stays), the rolling velocity against its spin.
  ContactGeometry wall_geometry(const Particles& p, std::size_t i, std::size_t w,
                                double delta) const {
    return wall_geometry_at(p, i, w, p.position[i], p.velocity[i],
                            rotating(p) ? p.angular_velocity[i] : Vec3::Zero(), delta);
  }
  // The same at a centre x, velocity v and spin s (the state moved along its rates, for event
  // tests).
  [[gnu::always_inline]] ContactGeometry wall_geometry_at(const Particles& p, std::size_t i,
                                                          std::size_t w, const Vec3& x,
                                                          const Vec3& v, const Vec3& s,
                                                          double delta) const {
    ContactGeometry g;
    g.normal = wall_normal(w, x);
    g.overlap = delta;
    g.lever_i = p.radius[i] - 0.5 * delta;
    g.relative_velocity = v;
    if (rotating(p))
      g.relative_velocity += s.cross(-g.lever_i * g.normal);
    // A wall that moves as a whole also moves along its normal: then the dashpot sees it too.
    if (moving_ && (kTangential || geometry_moves_)) [[unlikely]]
      g.relative_velocity -= wall_surface_velocity(w, x - g.lever_i * g.normal);
    g.pair = wall_pair(p, i);
    if constexpr (Model::has_rolling) {
      g.rolling_velocity = s;
      if (moving_) [[unlikely]]
        g.rolling_velocity -= wall_spin(w);
      g.rolling_inertia = 1.4 * p.mass[i] * p.radius[i] * p.radius[i];
    }
    return g;
  }
  // The geometry of the pair (i, j) with centre offset d = x_i - x_j at distance dist.
  static ContactGeometry pair_geometry(const Particles& p, std::size_t i, std::size_t j,
                                       const Vec3& d, double dist, double delta) {
    ContactGeometry g;
    // Two centres that meet have no normal: any unit vector keeps the force finite (the
    // scene reader refuses such a start; in a run, the health checks then speak).
    g.normal = dist > 0.0 ? Vec3(d / dist) : Vec3::UnitZ();
    g.overlap = delta;
    g.relative_velocity = p.velocity[i] - p.velocity[j];
    g.lever_i = p.radius[i] - 0.5 * delta;
    g.lever_j = p.radius[j] - 0.5 * delta;
    if (rotating(p))
      g.relative_velocity += p.angular_velocity[i].cross(-g.lever_i * g.normal) -
                             p.angular_velocity[j].cross(g.lever_j * g.normal);
    g.pair = particle_pair(p, i, j);
    if constexpr (Model::has_rolling) {
      // Solid spheres about the contact point: I + m r^2 = 1.4 m r^2 each, in series.
      g.rolling_velocity =
          rotating(p) ? Vec3(p.angular_velocity[i] - p.angular_velocity[j]) : Vec3::Zero();
      g.rolling_inertia = 1.0 / (1.0 / (1.4 * p.mass[i] * p.radius[i] * p.radius[i]) +
                                 1.0 / (1.4 * p.mass[j] * p.radius[j] * p.radius[j]));
    }
    return g;
  }

  // A frozen contact's state (touching()): not touching, touching with its normal force
  // acting, or touching with a clamped law's force held at zero. Between events each acts
  // smoothly: the second with its force unclamped and continued, the third with none.
  static constexpr std::uint8_t kApart = 0, kActs = 1, kClamped = 2;

  // The contact's result through the model: while frozen, continued as its frozen state says.
  template <bool kE>
  ContactResult result(const Model& model, const ContactGeometry& g, State& state,
                       std::uint8_t frozen_state) const {
    if (!frozen_)
      return model.template evaluate<kE>(g, state, dt_);
    if (frozen_state == kClamped) {
      if constexpr (kE) { // no force, but its spring's energy and release, as unfrozen
        ContactResult r = model.template evaluate<kE>(g, state, dt_);
        r.force.setZero();
        r.torque_i.setZero();
        r.torque_j.setZero();
        r.dissipated.normal = -model.normal.elastic_force(g.overlap, g.pair) * g.normal_rate();
        return r;
      }
      return {};
    }
    return model.template evaluate<kE, true>(g, state, dt_);
  }

  template <bool kE>
  [[gnu::always_inline]] ContactResult pair_result(const ContactGeometry& g, State& state,
                                                   std::size_t k) {
    if constexpr (kCarries)
      if (frozen_ && integrator_carries_history_)
        return frozen_result(pair_model_, g, pair_active_[k], wall_slots_ + k);
    return result<kE>(pair_model_, g, state, frozen_ ? pair_active_[k] : kActs);
  }

  // --- event_rk4's tangential history (carry_history_in_integrator) ---
  // A frozen contact's slot in frozen_xi_: its wall entry, or wall_slots_ + its pair entry.
  // Its mode: frozen_slides_, and while sliding the direction frozen_u_ of the Coulomb force.
  //
  // The band around the Coulomb limit inside which a contact's mode is decided by where its
  // trial force is heading (slide_margin_rate) rather than by which side it is on: a history
  // reset to the limit has |trial| = mu F_b only up to rounding. A sticking contact's switch to
  // sliding is located where |trial| = (1 + kCapBand) mu F_b, a relative 1e-10 late.
  static constexpr double kCapBand = 1e-10;
  // A contact that begins (no history yet) inside its limit, whose trial force would reach it
  // within kInstant of the step, is taken as sliding: its force and its limit mu F_b may both
  // grow from zero (Hertz + Mindlin, at a ratio fixed by the impact angle), and a stick decided
  // there would end as soon as it is decided, after every freeze, an event at the start of
  // each substep. The margin |trial| - mu F_b is extrapolated from now and kAhead of the step
  // on (a one-sided difference: before now the contact may not exist). It costs a first-order
  // error over at most kInstant of the step, once per such start, and one trial per contact
  // start. A contact with a history is left to the band and the located event: its stick, if it
  // ends, ends later than the event's 1e-13 of a step (its margin is then above 1e-10 mu F_b).
  static constexpr double kAhead = 1e-6, kInstant = 1e-9;
  // m0 < 0 the margin now, m1 kAhead on: whether the stick would end within kInstant.
  static bool leaves_at_once(double m0, double m1) {
    return m0 < 0.0 && m1 > 0.0 && -m0 * kAhead < kInstant * (m1 - m0);
  }

  // The frozen contact's force: continued normal law, and the tangential force of its mode.
  template <bool kOn = kCarries>
  requires kOn ContactResult frozen_result(const Model& model, const ContactGeometry& g,
                                           std::uint8_t code, std::size_t slot) {
    if (code == kClamped) { // no normal force, so no friction: the history rests
      set_zero(frozen_xi_rate_[slot]);
      if constexpr (kRolls)
        set_zero(frozen_xi_rate_[slots_ + slot]);
      return {};
    }
    const FrozenTangential f{frozen_xi_[slot], frozen_u_[slot], frozen_slides_[slot] != 0};
    if constexpr (kRolls) {
      ContactResult out = model.evaluate_frozen(g, f, frozen_xi_rate_[slot]);
      const std::size_t r = slots_ + slot;
      const FrozenTangential fr{frozen_xi_[r], frozen_u_[r], frozen_slides_[r] != 0};
      model.add_frozen_rolling(g, fr, frozen_xi_rate_[r], out);
      return out;
    }
    return model.evaluate_frozen(g, f, frozen_xi_rate_[slot]);
  }

  // Calls f(slot, wall, entry, i, j or wall index) for every entry of the lists.
  template <class F> void for_each_entry(const Particles& p, F&& f) const {
    if (search_) {
      for (std::size_t k = 0; k < wall_candidates_.size(); ++k)
        f(k, true, k, wall_candidates_[k].particle, wall_candidates_[k].wall);
      const HalfList& list = search_->pairs();
      for (std::size_t i = 0; i + 1 < list.offsets.size(); ++i)
        for (std::uint32_t k = list.offsets[i]; k < list.offsets[i + 1]; ++k)
          f(wall_slots_ + k, false, std::size_t{k}, i, std::size_t{list.neighbors[k]});
    } else {
      const std::size_t nw = wall_count();
      for (std::size_t i = 0; i < p.size(); ++i)
        for (std::size_t w = 0; w < nw; ++w)
          f(i * nw + w, true, i * nw + w, i, w);
    }
  }

  // The contact's geometry at the state moved by tau along its rates (x + tau v, v + tau a,
  // w + tau alpha): at tau = 0 the geometry the frozen contact acts with.
  ContactGeometry moved_geometry(const Particles& p, bool wall, std::size_t i, std::size_t jw,
                                 double tau) const {
    const bool rot = rotating(p);
    const auto spin = [&](std::size_t k) -> Vec3 {
      return rot ? Vec3(p.angular_velocity[k] + tau * p.angular_acceleration[k]) : Vec3::Zero();
    };
    Vec3 xi = p.position[i] + tau * p.velocity[i];
    const Vec3 vi = p.velocity[i] + tau * p.acceleration[i];
    const Vec3 wi = spin(i);
    if (wall) {
      // A moving wall moves on too: the centre is moved by its relative velocity, so that the
      // extrapolation is the same in every frame (the wall's acceleration over tau is left out).
      if (geometry_moves_) [[unlikely]]
        xi -= tau * wall_body_velocity(jw, p.position[i]);
      return wall_geometry_at(p, i, jw, xi, vi, wi,
                              acting_overlap(wall_reach(jw, xi, p.radius[i])));
    }
    ContactGeometry g;
    const std::size_t j = jw;
    Vec3 d = xi - (p.position[j] + tau * p.velocity[j]);
    if (box_.any()) [[unlikely]]
      d -= box_.image_shift(d);
    const double dist = d.norm();
    g.normal = dist > 0.0 ? Vec3(d / dist) : Vec3::UnitZ();
    g.overlap = acting_overlap(p.radius[i] + p.radius[j] - dist);
    g.lever_i = p.radius[i] - 0.5 * g.overlap;
    g.lever_j = p.radius[j] - 0.5 * g.overlap;
    g.relative_velocity = vi - (p.velocity[j] + tau * p.acceleration[j]) +
                          wi.cross(-g.lever_i * g.normal) - spin(j).cross(g.lever_j * g.normal);
    g.pair = particle_pair(p, i, j);
    if constexpr (Model::has_rolling) {
      g.rolling_velocity = wi - spin(j);
      g.rolling_inertia = 1.0 / (1.0 / (1.4 * p.mass[i] * p.radius[i] * p.radius[i]) +
                                 1.0 / (1.4 * p.mass[j] * p.radius[j] * p.radius[j]));
    }
    return g;
  }

  // The rate of a margin m(s) along the motion, s the time moved from now, by a central
  // difference over +-tau, or one-sided where the contact is not touching on one side (it
  // begins or ends within tau: a law that stops at zero overlap has a kink there). tau is 1e-6
  // of the step (its rounding error is about 1e-10 of the force over the contact time), or
  // 1e-3 of `scale` if that is shorter: the time in which the overlap changes whole, below 1e-6
  // of the step at a contact's start and end; across a Hertz contact's end, where the held
  // history (~ F_n) shrinks faster than the motion moves it, the wider stencil straddled that
  // history's zero and gave a sliding contact's rate the wrong sign. Never below 1e-12 of the
  // step.
  // margin(s, touching) sets touching to whether the contact touches at s.
  template <class Margin> double margin_rate(Margin&& margin, double scale) const {
    const double tau = std::max(std::min(1e-6 * step_, 1e-3 * scale), 1e-12 * step_);
    bool ahead = false, behind = false, now = false;
    const double mp = margin(tau, ahead), mm = margin(-tau, behind);
    if (ahead && behind)
      return (mp - mm) / (2.0 * tau);
    const double m0 = margin(0.0, now);
    if (behind)
      return (m0 - mm) / tau;
    if (ahead)
      return (mp - m0) / tau;
    return 0.0;
  }
  // The time over which a value of size `size` changes whole at `rate` (infinite if it does not).
  static double time_to_change(double size, double rate) {
    return rate != 0.0 ? std::abs(size / rate) : std::numeric_limits<double>::infinity();
  }
  // Whether a frozen contact whose geometry is g touches: a law continued below zero overlap
  // always does.
  static bool touches(const ContactGeometry& g) {
    return Model::continues_below_zero || g.overlap > 0.0;
  }

  // For a contact sliding along u: the rate of |trial| - mu F_b along the motion, the history
  // held at the limit and moving as in sticking (xi' = v_t) (margin_rate). Positive: the trial
  // force leaves the limit's circle, the slide goes on; negative: it falls inside, the contact
  // sticks (the continuous form of the law's per-step test).
  template <bool kOn = kCarries>
  requires kOn double slide_margin_rate(const Particles& p, const Model& model, bool wall,
                                        std::size_t i, std::size_t jw, const Vec3& u) const {
    const ContactGeometry g0 = moved_geometry(p, wall, i, jw, 0.0);
    const auto t0 = model.trial(g0, Vec3::Zero());
    if (!(t0.cap > 0.0)) // no friction (mu = 0): the contact slides at zero force for good
      return 0.0;
    const Vec3 held = history_holding(t0.springs, t0.cap * into_tangent_plane(u, g0.normal), t0.vt);
    const double scale = time_to_change(g0.overlap, g0.normal_rate());
    return margin_rate(
        [&](double s, bool& touching) {
          const ContactGeometry g = moved_geometry(p, wall, i, jw, s);
          touching = touches(g);
          const auto t = model.trial(g, held + s * t0.vt);
          return t.force.norm() - t.cap;
        },
        scale);
  }
  // The same for a rolling spring (EPSD) at its cap along u: the rate of |m_k| - mu_r R* F_b,
  // m_k held at the cap and moving as in sticking (m_k' = -k_r w_r).
  template <bool kOn = kRolls>
  requires kOn double roll_margin_rate(const Particles& p, const Model& model, bool wall,
                                       std::size_t i, std::size_t jw, const Vec3& u) const {
    const ContactGeometry g0 = moved_geometry(p, wall, i, jw, 0.0);
    const auto t0 = model.rolling_trial(g0, Vec3::Zero());
    if (!(t0.cap > 0.0))
      return 0.0;
    const Vec3 held = t0.cap * into_tangent_plane(u, g0.normal);
    const double scale = time_to_change(g0.overlap, g0.normal_rate());
    return margin_rate(
        [&](double s, bool& touching) {
          const ContactGeometry g = moved_geometry(p, wall, i, jw, s);
          touching = touches(g);
          const auto t = model.rolling_trial(g, held + s * t0.rate);
          return t.m_k.norm() - t.cap;
        },
        scale);
  }
  // Whether a model's rolling law has a spring whose mode event_rk4 follows (EPSD); the
  // constant torque has no state.
  static bool rolling_spring(const Model& model) {
    if constexpr (kRolls)
      return model.rolling.has_spring();
    else
      return false;
  }

  // At freeze(): each acting contact's history into frozen_xi_ and its rate, and its mode: it
  // slides if its trial force exceeds the limit (the history is then reset to the limit's), or
  // is at the limit and heading out; otherwise it sticks. Contacts no longer touching end.
  template <bool kOn = kCarries>
  requires kOn void load_frozen_history(const Particles& p) {
    wall_slots_ = search_ ? wall_candidates_.size() : p.size() * wall_count();
    slots_ = wall_slots_ + (search_ ? search_->pairs().neighbors.size() : 0);
    // With a rolling law, its slots follow the tangential ones: slots_ + slot.
    const std::size_t blocks = kRolls ? 2 : 1;
    frozen_xi_.assign(blocks * slots_, Vec3::Zero());
    frozen_xi_rate_.assign(blocks * slots_, Vec3::Zero());
    frozen_u_.assign(blocks * slots_, Vec3::Zero());
    frozen_slides_.assign(blocks * slots_, 0);
    if (!triangles_.empty())
      hand_over_frozen(p);
    for_each_entry(
        p, [&](std::size_t slot, bool wall, std::size_t entry, std::size_t i, std::size_t jw) {
          ContactHistory<State>& h = wall ? wall_history_ : pair_history_;
          const std::uint8_t code = wall ? wall_active_[entry] : pair_active_[entry];
          if (code == kApart) {
            h.end(entry);
            return;
          }
          State& state = h.begin(entry);
          Vec3 xi = state.tangential.xi;
          if constexpr (kRolls) {
            Vec3 mk = state.rolling.m_k;
            const Model& model = wall ? wall_model_ : pair_model_;
            const std::size_t r = slots_ + slot;
            if (code == kActs && rolling_spring(model)) {
              const auto t = model.rolling_trial(moved_geometry(p, wall, i, jw, 0.0), mk);
              mk = t.m_k;
              const double m = mk.norm();
              Vec3 u = m > 0.0 ? Vec3(mk / m) : Vec3::Zero();
              bool slides = m > t.cap * (1.0 + kCapBand) || !(t.cap > 0.0); // as below
              const auto ahead = [&] {
                return model.rolling_trial(moved_geometry(p, wall, i, jw, kAhead * step_),
                                           mk + kAhead * step_ * t.rate);
              };
              if (!slides && m > 0.0 && m >= t.cap * (1.0 - kCapBand)) {
                slides = roll_margin_rate(p, model, wall, i, jw, u) > 0.0;
              } else if (!slides && !(m > 0.0)) { // a spring that begins (kInstant)
                const auto a = ahead();
                slides = leaves_at_once(m - t.cap, a.m_k.norm() - a.cap);
              }
              if (slides && !(m > 0.0)) {
                const Vec3 d = ahead().m_k;
                u = d.norm() > 0.0 ? Vec3(d.normalized()) : Vec3::Zero();
              }
              if (slides) {
                mk = t.cap * u;
                frozen_u_[r] = u;
                frozen_slides_[r] = 1;
              }
              frozen_xi_rate_[r] = t.rate;
            }
            frozen_xi_[r] = mk;
          }
          if (code == kActs) {
            const Model& model = wall ? wall_model_ : pair_model_;
            const auto t = model.trial(moved_geometry(p, wall, i, jw, 0.0), xi);
            xi = t.xi;
            const double f = t.force.norm();
            Vec3 u = f > 0.0 ? Vec3(t.force / f) : Vec3::Zero();
            // No limit (mu F_b = 0: no friction, or no normal force) is a slide at zero force:
            // a zero trial force there (a history held at that limit) must not stick, since any
            // motion at all would break the stick at once (and again after every freeze).
            bool slides = f > t.cap * (1.0 + kCapBand) || !(t.cap > 0.0);
            const auto ahead = [&] {
              return model.trial(moved_geometry(p, wall, i, jw, kAhead * step_),
                                 xi + kAhead * step_ * t.vt);
            };
            if (!slides && f > 0.0 && f >= t.cap * (1.0 - kCapBand)) {
              slides = slide_margin_rate(p, model, wall, i, jw, u) > 0.0;
            } else if (!slides && xi.squaredNorm() == 0.0) { // a contact that begins (kInstant)
              const auto a = ahead();
              slides = leaves_at_once(f - t.cap, a.force.norm() - a.cap);
            }
            if (slides && !(f > 0.0)) { // the direction the force takes as it leaves zero
              const Vec3 d = ahead().force;
              u = d.norm() > 0.0 ? Vec3(d.normalized()) : Vec3::Zero();
            }
            if (slides) {
              xi = history_holding(t.springs, t.cap * u, t.vt);
              frozen_u_[slot] = u;
              frozen_slides_[slot] = 1;
            }
            frozen_xi_rate_[slot] = t.vt;
          }
          frozen_xi_[slot] = xi;
        });
  }

  // Whether an acting frozen contact has switched: a sticking one's trial force past the limit,
  // a sliding one's heading inside it.
  template <bool kOn = kCarries>
  requires kOn bool mode_changed(const Particles& p) const {
    bool any = false;
    for_each_entry(p, [&](std::size_t slot, bool wall, std::size_t entry, std::size_t i,
                          std::size_t jw) {
      if (any || (wall ? wall_active_[entry] : pair_active_[entry]) != kActs)
        return;
      const Model& model = wall ? wall_model_ : pair_model_;
      const ContactGeometry g0 = moved_geometry(p, wall, i, jw, 0.0);
      // A contact that ends within kInstant of the step has no switch worth locating: its
      // overlap is then near the rounding of its positions, and its mode's tests with it (a
      // Hertz contact's slide flipped to stick and back there, after every freeze).
      if (g0.normal_rate() < 0.0 && time_to_change(g0.overlap, g0.normal_rate()) < kInstant * step_)
        return;
      if (frozen_slides_[slot]) {
        any = slide_margin_rate(p, model, wall, i, jw, frozen_u_[slot]) < 0.0;
      } else {
        const auto t = model.trial(g0, frozen_xi_[slot]);
        any = t.force.norm() > t.cap * (1.0 + kCapBand);
      }
      if constexpr (kRolls) {
        const std::size_t r = slots_ + slot;
        if (any || !rolling_spring(model))
          return;
        if (frozen_slides_[r]) {
          any = roll_margin_rate(p, model, wall, i, jw, frozen_u_[r]) < 0.0;
        } else {
          const auto t = model.rolling_trial(g0, frozen_xi_[r]);
          any = t.m_k.norm() > t.cap * (1.0 + kCapBand);
        }
      }
    });
    return any;
  }

  // The frozen histories back into the tables: a sticking contact's displacement (in its
  // tangent plane), a sliding one's reset to the limit along the direction its trial force has
  // reached (in a plane the slide's direction, which turns only where it would in 3D, is so
  // updated once per substep).
  void write_back_frozen_history(const Particles& p) override {
    if constexpr (kCarries) {
      for_each_entry(p, [&](std::size_t slot, bool wall, std::size_t entry, std::size_t i,
                            std::size_t jw) {
        const std::uint8_t code = wall ? wall_active_[entry] : pair_active_[entry];
        if (code == kApart)
          return;
        Vec3 xi = frozen_xi_[slot];
        if (code == kActs) {
          const Model& model = wall ? wall_model_ : pair_model_;
          const ContactGeometry g = moved_geometry(p, wall, i, jw, 0.0);
          const auto t = model.trial(g, xi);
          xi = t.xi;
          if (frozen_slides_[slot]) {
            const double f = t.force.norm();
            const Vec3 u =
                f > 0.0 ? Vec3(t.force / f) : into_tangent_plane(frozen_u_[slot], g.normal);
            xi = history_holding(t.springs, t.cap * u, t.vt);
          }
        }
        State& state = (wall ? wall_history_ : pair_history_).begin(entry);
        state.tangential.xi = xi;
        if constexpr (kRolls) {
          // The rolling spring likewise: sliding, at the cap along the direction its
          // integrated trial has reached.
          const std::size_t r = slots_ + slot;
          Vec3 mk = frozen_xi_[r];
          const Model& model = wall ? wall_model_ : pair_model_;
          if (code == kActs && rolling_spring(model)) {
            const ContactGeometry g = moved_geometry(p, wall, i, jw, 0.0);
            const auto t = model.rolling_trial(g, mk);
            mk = t.m_k;
            if (frozen_slides_[r]) {
              const double m = mk.norm();
              mk = t.cap * (m > 0.0 ? Vec3(mk / m) : into_tangent_plane(frozen_u_[r], g.normal));
            }
          }
          state.rolling.m_k = mk;
        }
      });
    } else {
      (void)p;
    }
  }

  template <bool kE>
  ContactResult wall_result(const Particles& p, std::size_t i, std::size_t w, double delta,
                            std::size_t entry) {
    const ContactGeometry g = wall_geometry(p, i, w, delta);
    if constexpr (kCarries)
      if (frozen_ && integrator_carries_history_)
        return frozen_result(wall_model_, g, wall_active_[entry], entry);
    State scratch{};
    State& state = history_of(wall_history_, entry, scratch);
    return result<kE>(wall_model_, g, state, frozen_ ? wall_active_[entry] : kActs);
  }
  template <bool kE>
  void apply_wall(Particles& p, std::size_t i, std::size_t w, double delta, std::size_t entry,
                  ContactEnergy* tally) {
    const ContactResult c = wall_result<kE>(p, i, w, delta, entry);
    if constexpr (kE) {
      tally->add(c);
      if (moving_ && (kTangential || geometry_moves_))
        tally->boundary += boundary_power(p, i, w, delta, c);
    }
    p.force[i] += c.force;
    if (rotating(p))
      p.torque[i] += c.torque_i;
    ++p.contacts[i];
  }

  // The power of wall w's moving surface on particle i through the contact c at overlap delta:
  // its force times the surface's velocity at the contact point, and a rolling torque times the
  // surface's spin (the laws dissipate against the velocities relative to the wall).
  double boundary_power(const Particles& p, std::size_t i, std::size_t w, double delta,
                        const ContactResult& c) const {
    const Vec3 arm = -(p.radius[i] - 0.5 * delta) * wall_normal(w, p.position[i]);
    double power = c.force.dot(wall_surface_velocity(w, p.position[i] + arm));
    if constexpr (Model::has_rolling)
      if (rotating(p))
        power += (c.torque_i - arm.cross(c.force)).dot(wall_spin(w));
    return power;
  }

  // The state a contact at entry k acts with: its history, or (frozen, or a model without
  // history) a scratch that nothing keeps.
  State& history_of(ContactHistory<State>& h, std::size_t k, State& scratch) {
    if constexpr (Model::has_state)
      if (!frozen_)
        return h.begin(k);
    (void)h, (void)k;
    return scratch;
  }
  void end_history(ContactHistory<State>& h, std::size_t k) {
    if constexpr (Model::has_state)
      if (!frozen_)
        h.end(k);
    (void)h, (void)k;
  }

  // Sums in registers, stores once: this runs at every step of a particle resting on a wall.
  // The planes and the cylinders in loops of their own, so that a scene of planes pays one size
  // test for the cylinders.
  Vec3 wall_pass(Particles& p, std::size_t i, double& deepest) override {
    const Vec3 x = p.position[i];
    const double r = p.radius[i];
    const std::size_t nw = wall_count(), np = planes_.size();
    Vec3 f = Vec3::Zero(), t = Vec3::Zero();
    int contacts = 0;
    double gap = std::numeric_limits<double>::infinity();
    const auto wall = [&](std::size_t w, double delta) {
      gap = std::min(gap, -delta);
      if (delta > 0.0) {
        // Never frozen here (event_rk4 takes the frozen loop in evaluate): the plain law.
        State scratch{};
        State& state = history_of(wall_history_, i * nw + w, scratch);
        const ContactResult c =
            wall_model_.template evaluate<false>(wall_geometry(p, i, w, delta), state, dt_);
        f += c.force;
        if (rotating(p))
          t += c.torque_i;
        ++contacts;
        deepest = std::max(deepest, delta / r);
      } else {
        end_history(wall_history_, i * nw + w);
      }
    };
    if (plates_) [[unlikely]]
      for (std::size_t w = 0; w < np; ++w)
        wall(w, plane_overlap(w, x, r));
    else
      for (std::size_t w = 0; w < np; ++w)
        wall(w, overlap(planes_[w], x, r));
    const std::size_t nf = first_triangle();
    for (std::size_t w = np; w < nf; ++w)
      [[unlikely]] wall(w, cylinders_[w - np].overlap(x, r));
    if (nw > nf) [[unlikely]] {
      // The triangles in reach (and those whose contact is ending), then their hand-overs. The
      // fused pass may run on several threads: a buffer of each thread's own.
      thread_local std::vector<MeshEntry> group;
      group.clear();
      for (std::size_t w = nf; w < nw; ++w) {
        const auto tri = static_cast<std::uint32_t>(w - nf);
        const TriangleWalls::Contact c = triangles_.contact(tri, x);
        const double reach = r - c.distance;
        gap = std::min(gap, -reach);
        const bool acts = reach > 0.0 && !triangles_.shadowed(tri, x, r, c);
        if (acts || history_touching(i * nw + w))
          group.push_back({i * nw + w, tri, acts ? reach : -kInfinity, acts});
      }
      hand_over(p, i, group);
      for (const MeshEntry& m : group)
        wall(nf + m.triangle, m.delta);
    }
    set_clearance(i, x, r, gap);
    p.force[i] = f;
    p.contacts[i] = contacts;
    if (rotating(p)) {
      p.torque[i] = t;
      p.angular_acceleration[i] = t * p.inv_inertia[i];
    }
    return f * p.inv_mass[i] + gravity_;
  }
  static constexpr double kInfinity = std::numeric_limits<double>::infinity();
  bool history_touching(std::size_t entry) const {
    if constexpr (Model::has_state)
      return wall_history_.touching(entry);
    (void)entry;
    return false;
  }

  // --- triangle meshes (walls/triangle_mesh.hpp) ---
  // One particle's triangle entries: its history entry, the triangle, the overlap it acts with
  // and whether it acts (touches and is not shadowed; while frozen, whether it is in the set).
  struct MeshEntry {
    std::size_t entry;
    std::uint32_t triangle;
    double delta;
    bool acts;
  };
  // Scratch: the entries of the particle at hand, in the serial loops (the fused pass, which may
  // be threaded, keeps its own per thread).
  std::vector<MeshEntry> mesh_;

  // The triangle candidates of one particle from candidate k on (a particle's candidates run in
  // wall order, so its triangles end its run) into mesh_; returns the candidate after them.
  std::size_t gather_mesh_candidates(std::size_t k) {
    mesh_.clear();
    const std::size_t nf = first_triangle(), i = wall_candidates_[k].particle;
    for (; k < wall_candidates_.size() && wall_candidates_[k].particle == i; ++k)
      mesh_.push_back({k, static_cast<std::uint32_t>(wall_candidates_[k].wall - nf), 0.0, false});
    return k;
  }
  // Particle i against the triangles in mesh_: each acts with its overlap unless a neighbour
  // shadows it, after the hand-overs.
  template <bool kE> void mesh_contacts(Particles& p, std::size_t i, ContactEnergy* tally) {
    const Vec3& x = p.position[i];
    const double r = p.radius[i];
    for (MeshEntry& m : mesh_) {
      m.delta = frozen_ ? triangles_.reach(m.triangle, x, r) : triangles_.overlap(m.triangle, x, r);
      m.acts = frozen_ ? wall_active_[m.entry] != kApart : m.delta > 0.0;
    }
    if (!frozen_)
      hand_over(p, i, mesh_);
    const std::size_t nf = first_triangle();
    for (const MeshEntry& m : mesh_)
      wall_contact_with<kE>(p, i, nf + m.triangle, m.entry, m.delta, tally);
  }
  // A contact on a flat or gently bent mesh moves from triangle to triangle as its sphere rolls
  // or slides: where one begins on a triangle while another of the same particle ends on a
  // neighbour (sharing a vertex) of the same mesh, the new one takes over the old one's history
  // (its tangential and rolling springs), the best aligned by normal if several end. So a
  // sphere held by friction on a triangulated slope stays held across the edges.
  void hand_over(const Particles& p, std::size_t i, const std::vector<MeshEntry>& group) {
    if constexpr (Model::has_state) {
      for (const MeshEntry& b : group) {
        if (!b.acts || wall_history_.touching(b.entry))
          continue;
        const Vec3 nb = triangles_.normal(b.triangle, p.position[i]);
        const MeshEntry* best = nullptr;
        double aligned = -2.0;
        for (const MeshEntry& a : group) {
          if (a.acts || !wall_history_.touching(a.entry) ||
              triangles_.mesh_of(a.triangle) != triangles_.mesh_of(b.triangle) ||
              !triangles_.adjacent(a.triangle, b.triangle))
            continue;
          const double c = nb.dot(triangles_.normal(a.triangle, p.position[i]));
          if (c > aligned) {
            aligned = c;
            best = &a;
          }
        }
        if (best)
          wall_history_.hand_over(best->entry, b.entry);
      }
    } else {
      (void)p, (void)i, (void)group;
    }
  }

  // The hand-overs at a freeze: between the contacts that begin and end in the frozen set.
  void hand_over_frozen(const Particles& p) {
    const auto run = [&](std::size_t i) {
      for (MeshEntry& m : mesh_)
        m.acts = wall_active_[m.entry] != kApart;
      hand_over(p, i, mesh_);
    };
    const std::size_t nf = first_triangle(), nw = wall_count();
    if (search_) {
      for (std::size_t k = 0; k < wall_candidates_.size();) {
        if (wall_candidates_[k].wall < nf) {
          ++k;
          continue;
        }
        const std::size_t i = wall_candidates_[k].particle;
        k = gather_mesh_candidates(k);
        run(i);
      }
      return;
    }
    for (std::size_t i = 0; i < p.size(); ++i) {
      mesh_.clear();
      for (std::size_t w = nf; w < nw; ++w)
        mesh_.push_back({i * nw + w, static_cast<std::uint32_t>(w - nf), 0.0, false});
      run(i);
    }
  }

  void particles_removed(Particles& p) override {
    if (search_) {
      search_->invalidate();
      if (box_.any())
        refresh_lists_wrapping(p);
      else
        refresh_lists(p);
    } else {
      prepare_wall_entries(p);
    }
    clearance2_.clear();
  }

  // Without a search, wall contact k is particle slot k / walls x wall k % walls.
  void prepare_wall_entries(const Particles& p) override {
    if constexpr (Model::has_state)
      if (const std::size_t nw = wall_count(); wall_history_.size() != p.size() * nw)
        wall_history_.rebind(p.size() * nw,
                             [&](std::size_t k) { return wall_contact_key(p.id[k / nw], k % nw); });
  }

  // Brings the pair list up to date; after a rebuild, the wall candidates and both histories.
  [[gnu::always_inline]] void refresh_lists(const Particles& p) {
    if (geometry_moves_) [[unlikely]]
      invalidate_if_walls_moved();
    if (!search_->update(p, threads_))
      return;
    after_rebuild(p);
  }
  // A wall candidate is found within the skin: a particle moves up to half of it before the
  // list is rebuilt, and a moving wall may take the other half.
  void invalidate_if_walls_moved() {
    if (wall_travel(built_time_, time_) > 0.5 * search_->skin())
      search_->invalidate();
  }
  void after_rebuild(const Particles& p) {
    built_time_ = time_;
    rebuild_wall_candidates(p, search_->skin());
    if constexpr (Model::has_state) {
      const HalfList& list = search_->pairs();
      std::vector<std::uint32_t> row_of(list.neighbors.size());
      for (std::size_t i = 0; i + 1 < list.offsets.size(); ++i)
        for (std::uint32_t k = list.offsets[i]; k < list.offsets[i + 1]; ++k)
          row_of[k] = static_cast<std::uint32_t>(i);
      pair_history_.rebind(list.neighbors.size(), [&](std::size_t k) {
        return pair_contact_key(p.id[row_of[k]], p.id[list.neighbors[k]]);
      });
      wall_history_.rebind(wall_candidates_.size(), [&](std::size_t k) {
        return wall_contact_key(p.id[wall_candidates_[k].particle], wall_candidates_[k].wall);
      });
    }
  }

  struct WallCandidate {
    std::uint32_t particle, wall;
  };

  // The state of each wall contact (by entry) and pair-list entry at this state: kApart,
  // kActs or kClamped.
  std::uint8_t wall_state(const Particles& p, std::size_t i, std::size_t w) const {
    const double delta = wall_overlap(w, p.position[i], p.radius[i]);
    if (!(delta > 0.0))
      return kApart;
    if (!wall_model_.normal.clamps())
      return kActs; // no geometry needed: the force always acts
    return wall_model_.normal_acts(wall_geometry(p, i, w, delta)) ? kActs : kClamped;
  }
  // Sized once and written by index: push_back's out-of-line growth path cost event_rk4 a call per
  // contact at every changed() test.
  [[gnu::always_inline]] void touching(const Particles& p, std::vector<std::uint8_t>& walls,
                                       std::vector<std::uint8_t>& pairs) const {
    if (search_) {
      walls.resize(wall_candidates_.size());
      for (std::size_t k = 0; k < wall_candidates_.size(); ++k)
        walls[k] = wall_state(p, wall_candidates_[k].particle, wall_candidates_[k].wall);
      const HalfList& list = search_->pairs();
      pairs.resize(list.neighbors.size());
      for (std::size_t i = 0; i + 1 < list.offsets.size(); ++i)
        for (std::uint32_t k = list.offsets[i]; k < list.offsets[i + 1]; ++k) {
          const std::uint32_t j = list.neighbors[k];
          const Vec3 d = separation(p, i, j);
          const double reach = p.radius[i] + p.radius[j];
          if (!(d.squaredNorm() < reach * reach)) {
            pairs[k] = kApart;
            continue;
          }
          if (!pair_model_.normal.clamps()) {
            pairs[k] = kActs;
            continue;
          }
          const double dist = d.norm();
          pairs[k] = pair_model_.normal_acts(pair_geometry(p, i, j, d, dist, reach - dist))
                         ? kActs
                         : kClamped;
        }
    } else {
      pairs.clear();
      const std::size_t nw = wall_count();
      walls.resize(p.size() * nw);
      for (std::size_t i = 0; i < p.size(); ++i)
        for (std::size_t w = 0; w < nw; ++w)
          walls[i * nw + w] = wall_state(p, i, w);
    }
  }

  // A plane's or a cylinder's contact (w < first_triangle(): a triangle's are mesh_contacts',
  // where a frozen one is continued with its overlap as if it were alone). Inlined: out of line,
  // event_rk4's frozen loop over DEM02's six walls took 1.2 times the instructions.
  template <bool kE>
  [[gnu::always_inline]] void wall_contact(Particles& p, std::size_t i, std::size_t w,
                                           std::size_t entry, ContactEnergy* tally) {
    wall_contact_with<kE>(p, i, w, entry, wall_overlap(w, p.position[i], p.radius[i]), tally);
  }
  template <bool kE>
  [[gnu::always_inline]] void wall_contact_with(Particles& p, std::size_t i, std::size_t w,
                                                std::size_t entry, double delta,
                                                ContactEnergy* tally) {
    if (frozen_) {
      if (!wall_active_[entry])
        return;
      delta = acting_overlap(delta);
    } else if (delta <= 0.0) {
      end_history(wall_history_, entry);
      return;
    }
    apply_wall<kE>(p, i, w, delta, entry, tally);
    deepest_wall_overlap_ratio_ = std::max(deepest_wall_overlap_ratio_, delta / p.radius[i]);
  }

  // Walls a particle may touch before the next rebuild: within radius + skin.
  void rebuild_wall_candidates(const Particles& p, double skin) {
    wall_candidates_.clear();
    for (std::size_t i = 0; i < p.size(); ++i)
      for (std::size_t k = 0; k < wall_count(); ++k)
        if (wall_reach(k, p.position[i], p.radius[i]) > -skin)
          wall_candidates_.push_back(
              {static_cast<std::uint32_t>(i), static_cast<std::uint32_t>(k)});
  }

  // Row i of the half list: forces between i and its partners j > i. Forces on j below
  // `direct_end` go straight into p; the others are queued in `ghosts` for later.
  struct Ghost {
    std::uint32_t j;
    Vec3 f, t;
  };
  // Inlined: a call per row costs as much as a short row's work.
  // kP: periodic boundaries, each pair's image shift subtracted (a loop of its own, so that a
  // scene without them loads no shift).
  template <bool kE, bool kP>
  [[gnu::always_inline]] void pair_row(Particles& p, std::size_t i, const HalfList& list,
                                       std::size_t direct_end, std::vector<Ghost>* ghosts,
                                       ContactEnergy* tally) {
    const Vec3 xi = p.position[i];
    const double ri = p.radius[i];
    const bool rot = rotating(p);
    for (std::uint32_t k = list.offsets[i]; k < list.offsets[i + 1]; ++k) {
      const std::uint32_t j = list.neighbors[k];
      Vec3 d = xi - p.position[j];
      if constexpr (kP)
        d -= list.shift[k];
      const double reach = ri + p.radius[j];
      const double dist2 = d.squaredNorm();
      if (frozen_ ? !pair_active_[k] : dist2 >= reach * reach) {
        end_history(pair_history_, k);
        continue;
      }
      const double dist = std::sqrt(dist2);
      const ContactGeometry g =
          pair_geometry(p, i, j, d, dist, frozen_ ? acting_overlap(reach - dist) : reach - dist);
      State scratch{};
      State& state = history_of(pair_history_, k, scratch);
      const ContactResult c = pair_result<kE>(g, state, k);
      if constexpr (kE)
        tally->add(c);
      p.force[i] += c.force;
      ++p.contacts[i];
      if (rot)
        p.torque[i] += c.torque_i;
      if (j < direct_end) {
        p.force[j] -= c.force;
        ++p.contacts[j];
        if (rot)
          p.torque[j] += c.torque_j;
      } else {
        ghosts->push_back({j, -c.force, c.torque_j});
      }
    }
  }

  template <bool kE> void pair_contacts(Particles& p, ContactEnergy* tally) {
    if (box_.any()) [[unlikely]]
      pair_loop<kE, true>(p, tally);
    else
      pair_loop<kE, false>(p, tally);
  }
  template <bool kE, bool kP> void pair_loop(Particles& p, ContactEnergy* tally) {
    const HalfList& list = search_->pairs();
    const std::size_t n = p.size();
#ifdef _OPENMP
    // Threads take contiguous blocks of rows. Since j > i, a thread's forces on particles past
    // its block are the only ones another thread could also touch: those are queued and added
    // after the loop, in thread order. So a run is repeatable, and equals one thread's up to
    // the order of a few sums. A row's history entries belong to its thread alone.
    if (runs_parallel(n, threads_)) {
      ghosts_.resize(static_cast<std::size_t>(threads_));
      if constexpr (kE)
        thread_tallies_.assign(static_cast<std::size_t>(threads_), ContactEnergy{});
#pragma omp parallel num_threads(threads_)
      {
        const auto t = static_cast<std::size_t>(omp_get_thread_num());
        const auto nt = static_cast<std::size_t>(omp_get_num_threads());
        const std::size_t begin = n * t / nt, end = n * (t + 1) / nt;
        std::vector<Ghost>& g = ghosts_[t];
        g.clear();
        ContactEnergy* const mine = kE ? &thread_tallies_[t] : nullptr;
        for (std::size_t i = begin; i < end; ++i)
          pair_row<kE, kP>(p, i, list, end, &g, mine);
      }
      if constexpr (kE)
        for (const ContactEnergy& e : thread_tallies_) {
          ContactResult r;
          r.stored_energy = e.stored;
          r.stored_tangential = e.stored_tangential;
          r.stored_rolling = e.stored_rolling;
          r.dissipated = {e.normal,    e.tangential, e.rolling,
                          e.stiffness, e.sliding,    e.rolling_slip};
          tally->add(r);
        }
      const bool rot = rotating(p);
      for (const std::vector<Ghost>& g : ghosts_)
        for (const Ghost& h : g) {
          p.force[h.j] += h.f;
          ++p.contacts[h.j];
          if (rot)
            p.torque[h.j] += h.t;
        }
      return;
    }
#endif
    for (std::size_t i = 0; i < n; ++i)
      pair_row<kE, kP>(p, i, list, n, &unused_ghosts_, tally); // j < n always: none is queued
  }

  Model pair_model_;
  Model wall_model_;
  double dt_;
  std::vector<WallCandidate> wall_candidates_;
  std::vector<std::vector<Ghost>> ghosts_;
  std::vector<Ghost> unused_ghosts_;
  std::vector<ContactEnergy> thread_tallies_; // energy accounting: one per thread of the pair loop
  ContactHistory<State> pair_history_, wall_history_;
  std::vector<std::uint8_t> wall_active_, pair_active_; // the frozen set
  // event_rk4's carried history: the step (dt_ is then 0), the slots of wall entries, and each
  // frozen contact's slide direction and mode.
  double step_ = 0.0;
  std::size_t wall_slots_ = 0;
  std::size_t slots_ = 0; // every entry's; with a rolling law, its block starts here
  std::vector<Vec3> frozen_u_;
  std::vector<std::uint8_t> frozen_slides_;
  mutable std::vector<std::uint8_t> wall_now_, pair_now_; // scratch for changed()
};

} // namespace vdem

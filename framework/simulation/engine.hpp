#pragma once
// The step loop, templated on the integrator alone, which its per-particle loops inline. The
// forces are a ForceField (contact/contact_forces.hpp): one virtual call per force evaluation,
// the contact model and the search typed inside it; a scene's gas (forces/uniform_gas.hpp), if
// it has one, is added after each evaluation, so the contact loops never see it. Checks after
// every step that the run is still physical and stops with an InstabilityError that says what
// went wrong.
#include "base/errors.hpp"
#include "base/parallel.hpp"
#include "base/particles.hpp"
#include "base/time_reached.hpp"
#include "contact/contact_forces.hpp"
#include "forces/uniform_gas.hpp"
#include "integrators/integrators.hpp"
#include "walls/outlet.hpp"

#include <fmt/format.h>

#include <cmath>
#include <limits>
#include <memory>
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

namespace vdem {

struct EngineLimits {
  // Kinetic energy above which the run is declared blown up, J (infinite = no check).
  double max_kinetic_energy = std::numeric_limits<double>::infinity();
  // A particle moving more than this many radii in one step stops the run: its contacts would be
  // resolved in a step or two, or missed (a particle passing through a wall).
  double max_travel_per_step = 0.5;
  // What the scene's stability assessment says (the limit, the step needed): added to messages.
  std::string advice;
};

// Everything a run carries from one step to the next, as plain data: a run restored from it
// takes the steps the original run would have taken, to the last bit. The particles are whole
// (their fixed arrays, radius, mass, ids, come from the scene and must match); the accelerations
// are kept rather than evaluated again, since a scheme's last evaluation may have seen another
// velocity (velocity Verlet's half-kicked one). The neighbour lists are not kept: rebuilt at the
// restored positions, they hold every touching pair as before, and a row's pairs are summed in
// index order whatever the list (neighbor_search.hpp), so the forces are the same bits.
struct EngineState {
  long steps = 0;
  long evaluations = 0;
  Particles particles;
  IntegratorHistory integrator;              // e.g. Adams-Bashforth's previous rates
  std::vector<HistoryTable> contact_history; // none for a model without history
  // Periodic boundaries with a Verlet list: the positions its list was built at, so that a
  // restored run rebuilds the same list and wraps at the same steps (empty otherwise).
  std::vector<Vec3> list_built_at;
};

// A run's energy balance (doc/physics.md section 15), kept when the scene asks (`energy: true`,
// ForceField::enable_energy_accounting before the engine is built): the mechanical energy at the
// current state and what the contacts dissipated since the start, by part. Without an integrator
// error, mechanical + dissipated = initial.
struct EnergyBalance {
  double kinetic_translational = 0.0; // J, sum m v^2 / 2
  double kinetic_rotational = 0.0;    // J, sum I w^2 / 2
  double potential = 0.0;             // J, -sum m g . x: zero with the centres at the origin
  double stored = 0.0;                // J, the contacts' springs: normal, tangential, rolling
  double normal = 0.0;                // J dissipated: the normal dashpots (and clamped releases)
  double tangential = 0.0;            // the tangential dashpots
  double sliding = 0.0;               // Coulomb slip (and springs lost as contacts ended)
  double rolling = 0.0;               // rolling dashpots, plastic rolling, constant torques
  double stiffness = 0.0; // the work of stiffnesses that follow the overlap (Mindlin, Hertz k_r)
  double initial = 0.0;   // J, the mechanical energy when accounting began
  // J, the work of moving wall surfaces (conveyor belts) on the particles: energy fed in.
  double boundary_work = 0.0;
  // J, the mechanical energy (kinetic, rotational, potential) the particles that left through
  // outlets took with them, each at the state it left in.
  double removed = 0.0;
  double mechanical() const {
    return kinetic_translational + kinetic_rotational + potential + stored;
  }
  double dissipated() const { return normal + tangential + sliding + rolling + stiffness; }
  // mechanical + dissipated + removed - initial - boundary work, J: the integrator's error in
  // the balance.
  double error() const { return mechanical() + dissipated() + removed - initial - boundary_work; }
};

template <class Integrator> class Engine {
public:
  using integrator_type = Integrator;

  Engine(Particles particles, std::unique_ptr<ForceField> forces, double dt, EngineLimits limits,
         std::optional<UniformGas> gas = std::nullopt)
      : p_(std::move(particles)), forces_(std::move(forces)), gas_(std::move(gas)), dt_(dt),
        limits_(limits), threads_(forces_->threads()),
        carries_history_(forces_->integrator_carries_history()) {
    for (std::size_t i = 0; i < p_.size(); ++i) {
      const double v_max = limits_.max_travel_per_step * p_.radius[i] / dt_;
      max_speed2_.push_back(v_max * v_max);
      if (p_.fixed(i))
        fixed_.push_back(i);
    }
    if (gas_ && forces_->energy_accounting())
      throw std::invalid_argument("energy accounting does not include a gas's work");
    periodic_ = forces_->periodic().any();
    // A staged scheme's evaluation that rebuilds the list wraps first; event_rk4's frozen stages
    // rebuild without wrapping, and a scene without pair contacts has no list: those are
    // wrapped after the step, where the list is due (ForceField::wrap_if_due).
    wrap_after_step_ = periodic_ && (!forces_->search() || !Integrator::staged);
    if (periodic_) // every particle starts inside the box, its image counts kept from there
      forces_->periodic().wrap_all(p_);
    stage_time_ = t0_;
    evaluate();
    if (forces_->energy_accounting())
      start_energy_accounting();
  }

  // Advances to t_end (or until observer(*this) returns false after a step): stops at the first
  // step whose time is at or past t_end (base/time_reached.hpp: "at" to a relative 1e-9), so a
  // run never ends short of t_end and overshoots it by less than one step; a t_end that is a
  // multiple of dt up to rounding (n * dt, or n * dt * (1 + 1e-12)) takes exactly n steps.
  template <class Observer> void run(double t_end, Observer&& observer) {
    const long last = steps_to_reach(t0_, t_end, dt_);
    // A scene without pair contacts with a staged integrator takes each step particle by
    // particle (fused_step); decided once per run.
    const bool fused = Integrator::staged && forces_->per_particle() && !p_.rotates() && !energy_ &&
                       fixed_.empty() && !periodic_ && outlets_.empty();
    while (steps_ < last) {
      advance(fused);
      if (!observer(static_cast<const Engine&>(*this)))
        break;
    }
  }
  void run(double t_end) {
    run(t_end, [](const Engine&) { return true; });
  }

  double time() const { return t0_ + static_cast<double>(steps_) * dt_; }
  long steps() const { return steps_; }
  long force_evaluations() const { // after the initial one
    return evaluations_;
  }
  double dt() const { return dt_; }
  const Particles& particles() const { return p_; }
  const ForceField& forces() const { return *forces_; }
  const UniformGas* gas() const { return gas_ ? &*gas_ : nullptr; }
  int threads() const { return threads_; }
  static const char* integrator_name() { return Integrator::name; }
  const Integrator& integrator() const { return integrator_; }

  EngineState state() const {
    return {steps_,
            evaluations_,
            p_,
            integrator_.history(),
            forces_->save_history(),
            forces_->periodic_list_built_at()};
  }
  // Continues from a state taken of an engine composed from the same scene. Throws
  // std::invalid_argument naming what does not fit (another number of particles, other ids).
  void restore(const EngineState& s) {
    const Particles& q = s.particles;
    if (q.size() != p_.size() || q.id != p_.id || q.rotates() != p_.rotates())
      throw std::invalid_argument(fmt::format("the state holds {} particles{}, the run {}{}",
                                              q.size(), q.rotates() ? " that rotate" : "",
                                              p_.size(), p_.rotates() ? " that rotate" : ""));
    if (s.steps < 0 || s.evaluations < 0)
      throw std::invalid_argument(fmt::format("the state is at step {}", s.steps));
    integrator_.restore_history(s.integrator);
    p_.position = q.position;
    p_.velocity = q.velocity;
    p_.acceleration = q.acceleration;
    p_.force = q.force;
    p_.contacts = q.contacts;
    // Image counts enter only the energy balance, which a resumed run does not keep.
    if (periodic_)
      p_.image = q.image.size() == q.size() ? q.image
                                            : std::vector<std::array<int, 3>>(q.size(), {0, 0, 0});
    if (p_.rotates()) {
      p_.angular_velocity = q.angular_velocity;
      p_.angular_acceleration = q.angular_acceleration;
      p_.torque = q.torque;
    }
    if (!s.list_built_at.empty() && s.list_built_at.size() != p_.size())
      throw std::invalid_argument(fmt::format("the state's list was built at {} positions, the "
                                              "run has {} particles",
                                              s.list_built_at.size(), p_.size()));
    // Moving walls stand where they stood at the state's time, before its lists are rebuilt.
    stage_time_ = t0_ + static_cast<double>(s.steps) * dt_;
    forces_->set_time(stage_time_);
    forces_->restore_history(s.contact_history, p_, s.list_built_at);
    steps_ = s.steps;
    evaluations_ = s.evaluations;
    // The balance is not part of the state: the contacts' energies at the restored state would
    // need an evaluation, which would advance the history. A resumed run keeps none.
    energy_ = false;
  }

  // The mechanical energy by part where the balance began, if the run keeps one.
  std::optional<EnergyBalance> energy_at_start() const {
    return energy_ ? std::optional<EnergyBalance>(start_) : std::nullopt;
  }
  // The energy balance at the current state, if the run keeps one.
  std::optional<EnergyBalance> energy() const {
    if (!energy_)
      return std::nullopt;
    EnergyBalance b = ledger_;
    mechanical_energy(b);
    // What the bodies fed the history springs, less what the springs hold more than at the
    // start (a contact that ended holds nothing: its spring's energy counts here).
    const ContactEnergy& c = forces_->contact_energy();
    b.sliding -= c.stored_tangential - tangential_at_start_;
    b.rolling += rolling_fed_ - (c.stored_rolling - rolling_at_start_);
    return b;
  }

  // Outlets (walls/outlet.hpp), before the run: after each step, a particle whose centre is in an
  // outlet's region (the first that holds it) leaves the run. Its partners keep that step's force
  // from it (their accelerations at this state were evaluated with it); an outlet where
  // particles fly free, as below an orifice, has none.
  void set_outlets(std::vector<Outlet> outlets) {
    outlets_ = std::move(outlets);
    tallies_.assign(outlets_.size(), OutletTally{});
  }
  const std::vector<Outlet>& outlets() const { return outlets_; }
  const std::vector<OutletTally>& outlet_tallies() const { return tallies_; }
  // Every particle that left, in the order it left.
  const std::vector<OutflowEvent>& outflow() const { return outflow_; }

  double kinetic_energy() const {
    double e = 0.0;
    for (std::size_t i = 0; i < p_.size(); ++i)
      e += 0.5 * p_.mass[i] * p_.velocity[i].squaredNorm();
    return e;
  }

private:
  // What an integrator sees of the engine: called, it re-evaluates accelerations at the current
  // state; freeze / unfreeze / changed serve integrators that locate contact events.
  // at(offset): the time of the next evaluations, offset into the step (a staged scheme's one
  // evaluation is at the step's end, where advance() sets it).
  struct System {
    Engine* e;
    void operator()() const {
      e->evaluate();
      ++e->evaluations_;
    }
    void at(double offset) const {
      if (e->forces_->walls_move()) [[unlikely]]
        e->stage_time_ = e->time() + offset;
    }
    void freeze() const { e->forces_->freeze(e->p_); }
    void unfreeze() const { e->forces_->unfreeze(e->p_); }
    bool changed() const { return e->forces_->changed(e->p_); }
    // The frozen contacts' tangential history as one more first-order pair (event_rk4).
    bool carries_history() const { return e->carries_history_; }
    OdePair history() const {
      return {e->forces_->frozen_history(), e->forces_->frozen_history_rate()};
    }
  };

  // What the health checks add up over particles. A NaN or infinity in any velocity makes ke2
  // non-finite. Positions are not summed: every integrator moves them with finite velocities
  // (bounded by the travel test), so a position turns non-finite only in a step whose velocities
  // do too, and the initial ones are checked by the scene reader. The travel test compares
  // |v|^2 with a bound per particle fixed at the start (no division).
  struct Health {
    double ke2 = 0.0; // twice the kinetic energy, J
    bool too_fast = false;
  };

  // The rates at the current state: contacts and gravity, then the gas's forces, if any (one
  // branch per evaluation, none per particle or contact).
  void evaluate() {
    forces_->set_time(stage_time_);
    forces_->evaluate(p_);
    if (gas_)
      gas_->add_to(p_, threads_);
    // Fixed particles feel their contacts' forces (the contact network reports them) but do not
    // move: every scheme then keeps their velocity zero and their position.
    if (!fixed_.empty()) [[unlikely]]
      hold_fixed();
  }
  [[gnu::noinline]] void hold_fixed() {
    for (const std::size_t i : fixed_) {
      set_zero(p_.acceleration[i]);
      if (p_.rotates())
        set_zero(p_.angular_acceleration[i]);
    }
  }

  [[gnu::noinline]] void remove_outflow() {
    std::vector<char>& keep = keep_;
    keep.assign(p_.size(), 1);
    bool any = false;
    const Vec3 g = forces_->gravity();
    for (std::size_t i = 0; i < p_.size(); ++i)
      for (std::size_t k = 0; k < outlets_.size(); ++k) {
        if (!outlets_[k].region.contains(p_.position[i]))
          continue;
        keep[i] = 0;
        any = true;
        ++tallies_[k].count;
        tallies_[k].mass += p_.mass[i];
        outflow_.push_back({time(), static_cast<int>(k), p_.id[i], p_.radius[i], p_.mass[i],
                            p_.position[i], p_.velocity[i]});
        if (energy_) {
          const Vec3 x = p_.image.empty()
                             ? p_.position[i]
                             : forces_->periodic().unwrapped(p_.position[i], p_.image[i]);
          ledger_.removed +=
              0.5 * p_.mass[i] * p_.velocity[i].squaredNorm() - p_.mass[i] * g.dot(x);
          if (p_.rotates())
            ledger_.removed += 0.5 * p_.angular_velocity[i].squaredNorm() / p_.inv_inertia[i];
        }
        break;
      }
    if (!any)
      return;
    p_.keep_only(keep);
    if (gas_)
      gas_->keep_only(keep);
    // The scheme's per-particle history (Adams-Bashforth's previous rates) follows its particles.
    IntegratorHistory h = integrator_.history();
    for (auto& [name, values] : h)
      if (values.size() == keep.size()) {
        std::size_t n = 0;
        for (std::size_t i = 0; i < keep.size(); ++i)
          if (keep[i])
            values[n++] = values[i];
        values.resize(n);
      }
    integrator_.restore_history(h);
    std::size_t n = 0;
    for (std::size_t i = 0; i < keep.size(); ++i)
      if (keep[i])
        max_speed2_[n++] = max_speed2_[i];
    max_speed2_.resize(n);
    fixed_.clear();
    for (std::size_t i = 0; i < p_.size(); ++i)
      if (p_.fixed(i))
        fixed_.push_back(i);
    forces_->particles_removed(p_);
  }

  // The balance starts at the state of the last evaluation (the initial one): its stored energy
  // and powers are those of this state, the history springs' losses count from here.
  void start_energy_accounting() {
    energy_ = true;
    const ContactEnergy& c = forces_->contact_energy();
    previous_ = before_previous_ = c; // Adams-Bashforth's first step: a(n-1) = a(n)
    tangential_at_start_ = c.stored_tangential;
    rolling_at_start_ = c.stored_rolling;
    rolling_fed_ = 0.0;
    ledger_ = {};
    mechanical_energy(ledger_);
    ledger_.initial = ledger_.mechanical();
    start_ = ledger_;
  }
  void mechanical_energy(EnergyBalance& b) const {
    b.kinetic_translational = b.kinetic_rotational = b.potential = 0.0;
    const Vec3 g = forces_->gravity();
    for (std::size_t i = 0; i < p_.size(); ++i) {
      b.kinetic_translational += 0.5 * p_.mass[i] * p_.velocity[i].squaredNorm();
      // Unwrapped: a particle that crossed a periodic face along gravity keeps its height.
      b.potential -=
          p_.mass[i] * g.dot(p_.image.empty()
                                 ? p_.position[i]
                                 : forces_->periodic().unwrapped(p_.position[i], p_.image[i]));
      if (p_.rotates())
        b.kinetic_rotational += 0.5 * p_.angular_velocity[i].squaredNorm() / p_.inv_inertia[i];
    }
    b.stored = forces_->contact_energy().stored;
  }
  // After a step: the dissipation powers integrated over it with the weights the scheme gives
  // the rates (Integrator::kRateWeights: of this step's end, its start, the step before).
  [[gnu::noinline]] void account_step() {
    const ContactEnergy& now = forces_->contact_energy();
    constexpr const double* w = Integrator::kRateWeights;
    const auto integrate = [&](double ContactEnergy::*part) {
      return dt_ * (w[0] * now.*part + w[1] * previous_.*part + w[2] * before_previous_.*part);
    };
    ledger_.normal += integrate(&ContactEnergy::normal);
    ledger_.tangential += integrate(&ContactEnergy::tangential);
    ledger_.rolling += integrate(&ContactEnergy::rolling);
    ledger_.stiffness += integrate(&ContactEnergy::stiffness);
    ledger_.sliding += integrate(&ContactEnergy::sliding);
    ledger_.boundary_work += integrate(&ContactEnergy::boundary);
    rolling_fed_ += integrate(&ContactEnergy::rolling_slip);
    before_previous_ = previous_;
    previous_ = now;
  }

  // One step, fused or staged, and its health checks. Always inlined, and so is the fused pass
  // below: left to GCC, the loop with an observer that reads a flag (vdem run's signal check)
  // took DEM02's steps 1.4-1.7x as long as the plain loop in one build, 1.06-1.09x with advance
  // inlined; with advance inlined but fused_step out of line (a call per step) the plain loop
  // took 1.35x as long as before (doc/performance.md, "Frictionless, before and after").
  [[gnu::always_inline]] void advance(bool fused) {
    if constexpr (Integrator::staged) {
      if (fused) {
        const Health h = gas_ ? fused_step<true>() : fused_step<false>();
        ++steps_;
        judge(h);
        return;
      }
    }
    // Only walls that move need the time: DEM02's step spent 1.02 times the instructions
    // computing it for nothing.
    if (forces_->walls_move()) [[unlikely]]
      stage_time_ = time() + dt_;
    integrator_.step(p_, dt_, threads_, System{this});
    ++steps_;
    if (wrap_after_step_) [[unlikely]]
      forces_->wrap_if_due(p_);
    if (energy_) [[unlikely]]
      account_step();
    check_health();
    if (!outlets_.empty()) [[unlikely]]
      remove_outflow();
  }

  // Both stages, the particle's forces and its health terms in one pass, with the particle's
  // state in registers. Same numbers as integrator_.step (see integrators.hpp). Rotation needs
  // no place here: rotating particles take the staged loop (run). Gas: whether the scene's gas
  // acts, chosen once per step, so a scene without one runs the loop it always ran.
  template <bool Gas> [[gnu::always_inline]] Health fused_step() requires Integrator::staged {
    integrator_.prepare(p_);
    ForceField& forces = *forces_;
    if (forces.walls_move()) [[unlikely]] {
      stage_time_ = time() + dt_;
      forces.set_time(stage_time_);
    }
    forces.begin_particle_pass(p_);
    const std::size_t n = p_.size();
    Vec3* const x = p_.position.data();
    Vec3* const v = p_.velocity.data();
    Vec3* const a = p_.acceleration.data();
    const double* const m = p_.mass.data();
    const double* const v2_max = max_speed2_.data();
    [[maybe_unused]] const UniformGas* const gas = gas_ ? &*gas_ : nullptr;
    const auto one = [&](std::size_t i, double& ke2, bool& too_fast, double& deepest)
        __attribute__((always_inline)) {
      Vec3 xi = x[i], vi = v[i];
      integrator_.template pre_force<Block::Translation>(i, xi, vi, a[i], dt_);
      x[i] = xi;
      v[i] = vi;
      Vec3 ai = forces.particle_acceleration(p_, i, xi, deepest);
      if constexpr (Gas)
        ai += gas->acceleration(i, vi);
      integrator_.post_force(vi, ai, dt_);
      v[i] = vi;
      a[i] = ai;
      const double v2 = vi.squaredNorm();
      ke2 += m[i] * v2;
      too_fast = too_fast || v2 > v2_max[i];
    };
    Health h;
    double deepest = 0.0;
    if (runs_parallel(n, threads_)) {
      double ke2 = 0.0;
      bool too_fast = false;
#pragma omp parallel for schedule(static) reduction(+ : ke2) reduction(|| : too_fast)           \
    reduction(max : deepest) num_threads(threads_)
      for (std::size_t i = 0; i < n; ++i)
        one(i, ke2, too_fast, deepest);
      h = {ke2, too_fast};
    } else {
      for (std::size_t i = 0; i < n; ++i)
        one(i, h.ke2, h.too_fast, deepest);
    }
    forces.end_particle_pass(deepest);
    ++evaluations_;
    return h;
  }

  void check_health() const {
    double ke2 = 0.0;
    bool too_fast = false;
    const std::size_t n = p_.size();
    const Vec3* const v = p_.velocity.data();
    const double* const m = p_.mass.data();
    const double* const v2_max = max_speed2_.data();
    const auto one = [&](std::size_t i, double& ke2_, bool& fast) {
      const double v2 = v[i].squaredNorm();
      ke2_ += m[i] * v2;
      fast = fast || v2 > v2_max[i];
    };
    if (runs_parallel(n, threads_)) {
#pragma omp parallel for schedule(static) reduction(+ : ke2) reduction(|| : too_fast)           \
    num_threads(threads_)
      for (std::size_t i = 0; i < n; ++i)
        one(i, ke2, too_fast);
    } else {
      for (std::size_t i = 0; i < n; ++i)
        one(i, ke2, too_fast);
    }
    judge({ke2, too_fast});
  }

  // One branch on the healthy path (NaN fails every comparison): the three tests are evaluated
  // unconditionally and combined with '&', not '&&'; the slow path says which check failed.
  void judge(const Health& h) const {
    constexpr double kMax = std::numeric_limits<double>::max();
    const double ke = 0.5 * h.ke2;
    const bool bounded = ke <= std::min(limits_.max_kinetic_energy, kMax);
    const bool inside = forces_->deepest_wall_overlap_ratio() < 1.0;
    const bool healthy = bounded & !h.too_fast & inside;
    if (!healthy) [[unlikely]]
      diagnose(h);
  }
  [[gnu::noinline]] void diagnose(const Health& h) const {
    const double ke = 0.5 * h.ke2;
    if (!std::isfinite(ke))
      fail(first_non_finite(), true);
    if (h.too_fast)
      fail_too_fast();
    if (forces_->deepest_wall_overlap_ratio() >= 1.0)
      fail("a particle centre has crossed a wall (overlap >= radius): the step is too large for "
           "the contact stiffness or the impact speed");
    if (ke > limits_.max_kinetic_energy)
      fail(fmt::format("kinetic energy {:.6g} J exceeds the bound {:.6g} J (energy blow-up)", ke,
                       limits_.max_kinetic_energy),
           true);
  }
  [[noreturn]] void fail_too_fast() const {
    double travel = 0.0; // the largest |v| dt / r
    for (std::size_t i = 0; i < p_.size(); ++i)
      travel = std::max(travel, p_.velocity[i].norm() * dt_ / p_.radius[i]);
    fail(fmt::format("a particle moves {:.3g} radii in one step (more than {}): fast impact, the "
                     "step must be below {:.4g} s for that speed",
                     travel, limits_.max_travel_per_step,
                     dt_ * limits_.max_travel_per_step / travel));
  }
  std::string first_non_finite() const {
    for (std::size_t i = 0; i < p_.size(); ++i)
      if (!p_.position[i].allFinite() || !p_.velocity[i].allFinite())
        return fmt::format("particle {} has a non-finite position or velocity", p_.id[i]);
    return "the kinetic energy is not finite";
  }
  // with_advice: the failure is the integrator's instability, so say what the limit is.
  [[noreturn]] void fail(const std::string& what, bool with_advice = false) const {
    throw InstabilityError(fmt::format(
        "unstable run at t = {:.9g} s (step {}, dt = {:.6g} s): {}{}", time(), steps_, dt_, what,
        with_advice && !limits_.advice.empty() ? "; " + limits_.advice : ""));
  }

  Particles p_;
  std::unique_ptr<ForceField> forces_;
  std::optional<UniformGas> gas_; // none: the scene declares no gas
  Integrator integrator_;
  double dt_;
  double t0_ = 0.0;
  double stage_time_ = 0.0; // the time of the next evaluation (moving walls stand there)
  long steps_ = 0;
  long evaluations_ = 0;
  EngineLimits limits_;
  int threads_;                    // of every particle loop of this run
  bool carries_history_;           // event_rk4 integrates the contacts' tangential history
  std::vector<double> max_speed2_; // (max_travel_per_step r / dt)^2 per particle, (m/s)^2
  // Energy accounting (energy()): off unless the force field keeps the contacts' energies.
  bool energy_ = false;
  EnergyBalance ledger_;           // the power parts integrated so far, the initial energy
  std::vector<std::size_t> fixed_; // the fixed particles' slots (Particles::fixed)
  bool periodic_ = false;          // periodic boundaries
  bool wrap_after_step_ = false;   // periodic without pair contacts: wrapped after each step
  EnergyBalance start_;            // the mechanical energy where the balance began
  ContactEnergy previous_, before_previous_; // the contacts' powers one and two evaluations back
  double tangential_at_start_ = 0.0, rolling_at_start_ = 0.0; // the history springs' energies
  double rolling_fed_ = 0.0; // J, the power fed to the rolling springs, integrated
  std::vector<Outlet> outlets_;
  std::vector<OutletTally> tallies_;  // by outlet
  std::vector<OutflowEvent> outflow_; // every particle that left
  std::vector<char> keep_;            // remove_outflow's scratch
};

} // namespace vdem

#pragma once
// Time integrators as the reference codes use them (doc/physics.md section 3). Each talks to the
// particle state and a callback that re-evaluates accelerations at the current state (Chrono's
// state interface), never to walls or laws. On entry p.acceleration (and p.angular_acceleration
// where the particles rotate) holds the rates at (x_n, v_n); on exit, those at the new state.
#include "base/parallel.hpp"
#include "base/particles.hpp"
#include "integrators/state.hpp"

#include <algorithm>
#include <array>
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

namespace vdem {

enum class IntegratorKind { SymplecticEuler, VelocityVerlet, AdamsBashforthMfix, EventRk4 };

// The names scene and case files use.
const char* to_string(IntegratorKind k);
std::optional<IntegratorKind> integrator_from_string(const std::string& name);
std::vector<std::string> integrator_names();

// What a scheme carries from one step to the next beyond the particles' state (a multistep
// scheme's previous rates), as named arrays of one Vec3 per particle: a checkpoint saves them
// and a resumed run restores them, so its steps are those the uninterrupted run takes.
struct NamedArray {
  std::string name;
  std::vector<Vec3> values;
};
using IntegratorHistory = std::vector<NamedArray>;

// A scheme with no history refuses one (a state from another scheme).
inline void expect_no_history(const char* scheme, const IntegratorHistory& h) {
  if (!h.empty())
    throw std::invalid_argument(std::string(scheme) + " keeps no history between steps, the " +
                                "state has '" + h.front().name + "'");
}

// The three classic schemes are written once, as two stages per particle and block around the
// force evaluation: pre_force (kicks and drift from the rates at the start of the step) and
// post_force (what needs the new rates). For a Rotation block the value q is a scratch the
// stage may drift and the caller drops (a sphere's orientation is not kept). step() runs the
// stages over all particles, with the force evaluation between; a scene without pair contacts
// runs them particle by particle in one fused pass instead (Engine), which gives the same
// numbers since each particle's forces then depend only on its own state.
template <class Staged, class Evaluate>
[[gnu::always_inline]] inline void staged_step(Staged& integ, Particles& p, double dt, int threads,
                                               Evaluate&& evaluate) {
  integ.prepare(p);
  // Rotation is a second block of the same stages; without it the loops are translation only.
  if (!p.rotates()) {
    for_each_index(p.size(), threads, [&](std::size_t i) {
      integ.template pre_force<Block::Translation>(i, p.position[i], p.velocity[i],
                                                   p.acceleration[i], dt);
    });
    evaluate();
    for_each_index(p.size(), threads,
                   [&](std::size_t i) { integ.post_force(p.velocity[i], p.acceleration[i], dt); });
    return;
  }
  for_each_index(p.size(), threads, [&](std::size_t i) {
    integ.template pre_force<Block::Translation>(i, p.position[i], p.velocity[i], p.acceleration[i],
                                                 dt);
    Vec3 no_orientation = Vec3::Zero();
    integ.template pre_force<Block::Rotation>(i, no_orientation, p.angular_velocity[i],
                                              p.angular_acceleration[i], dt);
  });
  evaluate();
  for_each_index(p.size(), threads, [&](std::size_t i) {
    integ.post_force(p.velocity[i], p.acceleration[i], dt);
    integ.post_force(p.angular_velocity[i], p.angular_acceleration[i], dt);
  });
}

// What the staged schemes share: step() over all particles, and stages that do nothing unless
// the scheme says otherwise (a scheme's own prepare or post_force hides these).
template <class Scheme> struct Staged {
  static constexpr bool staged = true;
  void prepare(const Particles&) {}
  IntegratorHistory history() const { return {}; }
  void restore_history(const IntegratorHistory& h) { expect_no_history(Scheme::name, h); }
  void post_force(Vec3&, const Vec3&, double) const {}
  template <class Evaluate> void step(Particles& p, double dt, int threads, Evaluate&& evaluate) {
    staged_step(static_cast<Scheme&>(*this), p, dt, threads, evaluate);
  }
};

// Semi-implicit (symplectic) Euler, MFIX EULER: u += dt a(n); q += dt u(n+1).
struct SymplecticEuler : Staged<SymplecticEuler> {
  static constexpr const char* name = "symplectic_euler";
  // The weights, in units of dt, that the scheme's velocity update gives the rates of the
  // evaluations at the step's end, its start and the step before (the engine integrates the
  // contacts' dissipation powers with them, doc/physics.md section 15): here a(n) alone.
  static constexpr double kRateWeights[3] = {0.0, 1.0, 0.0};
  template <Block B>
  [[gnu::always_inline]] void pre_force(std::size_t, Vec3& q, Vec3& u, const Vec3& a,
                                        double dt) const {
    u += dt * a;
    if constexpr (B == Block::Translation)
      q += dt * u;
  }
};

// Velocity Verlet, LAMMPS/LIGGGHTS fix nve/sphere: half kick, drift, forces, half kick (the
// angular velocity gets the same two half kicks). The forces see the half-step velocity, as in
// those codes, so the dashpot, and a gas's drag, are first order in dt (doc/physics.md
// section 7).
struct VelocityVerlet : Staged<VelocityVerlet> {
  static constexpr const char* name = "velocity_verlet";
  static constexpr double kRateWeights[3] = {0.5, 0.5, 0.0}; // half kicks with a(n), a(n+1)
  template <Block B>
  [[gnu::always_inline]] void pre_force(std::size_t, Vec3& q, Vec3& u, const Vec3& a,
                                        double dt) const {
    u += 0.5 * dt * a;
    if constexpr (B == Block::Translation)
      q += dt * u;
  }
  [[gnu::always_inline]] void post_force(Vec3& u, const Vec3& a, double dt) const {
    u += 0.5 * dt * a;
  }
};

// MFIX ADAMS_BASHFORTH: u(n+1) = u(n) + dt/2 (3 a(n) - a(n-1)); q(n+1) = q(n) + dt/2 (u(n) +
// u(n+1)); on the first step a(n-1) = a(n). Keeps a(n-1) of each block as its own state (MFIX
// advances the angular velocity the same way).
struct AdamsBashforthMfix : Staged<AdamsBashforthMfix> {
  static constexpr const char* name = "adams_bashforth_mfix";
  static constexpr double kRateWeights[3] = {0.0, 1.5, -0.5}; // 3/2 a(n) - 1/2 a(n-1)
  std::vector<Vec3> previous_acceleration;                    // a(n-1), translation
  std::vector<Vec3> previous_angular_acceleration;            // alpha(n-1), rotation

  // Empty before the first step (prepare then takes a(n-1) = a(n)).
  IntegratorHistory history() const {
    return {{"previous_acceleration", previous_acceleration},
            {"previous_angular_acceleration", previous_angular_acceleration}};
  }
  void restore_history(const IntegratorHistory& h) {
    for (std::vector<Vec3>* target : {&previous_acceleration, &previous_angular_acceleration}) {
      const char* name = target == &previous_acceleration ? "previous_acceleration"
                                                          : "previous_angular_acceleration";
      const auto it =
          std::find_if(h.begin(), h.end(), [&](const NamedArray& a) { return a.name == name; });
      if (it == h.end())
        throw std::invalid_argument(std::string("adams_bashforth_mfix's history has no '") + name +
                                    "'");
      *target = it->values;
    }
  }

  void prepare(const Particles& p) {
    if (previous_acceleration.size() != p.size())
      previous_acceleration = p.acceleration; // first step: a(n-1) = a(n)
    if (p.rotates() && previous_angular_acceleration.size() != p.size())
      previous_angular_acceleration = p.angular_acceleration;
  }
  template <Block B>
  [[gnu::always_inline]] void pre_force(std::size_t i, Vec3& q, Vec3& u, const Vec3& a, double dt) {
    Vec3& previous =
        B == Block::Translation ? previous_acceleration[i] : previous_angular_acceleration[i];
    const double h = 0.5 * dt;
    const Vec3 u_old = u;
    u += h * (3.0 * a - previous);
    if constexpr (B == Block::Translation)
      q += h * (u_old + u);
    previous = a;
  }
};

// Classic RK4 with contact events located inside the step. Contacts are frozen over each
// substep (the same set acts throughout, continued smoothly past zero overlap), so the forces
// are smooth and RK4 keeps its fourth order; when the touching set changes within a substep,
// the change is bracketed by bisection on the substep length to about 1e-13 of the step, the
// substep is taken to just past it, and the next one starts with the new set. Free flight
// under gravity is integrated exactly. Works for any number of particles and any law: the
// events are found from the contacts themselves (for pairs this needs a neighbour list with a
// skin, which compose gives it). It integrates the state in first-order form (state.hpp), so
// rotation is integrated with translation. Four force evaluations per step without an event,
// about 45 RK4 substeps per event.
struct EventRk4 {
  static constexpr const char* name = "event_rk4";
  // Events in a row found at the start of their substep after which step_with takes the rest
  // of the step without locating the switch.
  static constexpr int kMaxStalledEvents = 64;
  // Steps whose rest was so taken (a diagnostic: `vdem run` reports it, tests expect 0 where
  // every switch must be located; not part of a checkpoint).
  long unlocated_switches = 0;
  // Its stages are not kept: the trapezoid on the step's two ends (second order).
  static constexpr double kRateWeights[3] = {0.5, 0.5, 0.0};
  static constexpr bool staged = false;
  // Per first-order pair: the start values and rates, the current stage's rates and their
  // weighted sum; kept between steps, so no allocation per step.
  struct Buffers {
    std::vector<Vec3> y0, r0, k, sum;
  };
  std::array<Buffers, 3> buf;
  Buffers history_buf; // the frozen contacts' tangential history, where the system carries it
  // The buffers are scratch, filled afresh at every substep: nothing carries over.
  IntegratorHistory history() const { return {}; }
  void restore_history(const IntegratorHistory& h) { expect_no_history(name, h); }

  // One RK4 substep of length h over the N first-order pairs. N is a compile-time count (2:
  // translation; 3: with rotation), so each particle's pairs are handled in one loop.
  // H: the system carries the frozen contacts' tangential history, one more pair `hist` of
  // its own length (one entry per contact), advanced by the same stages.
  // t: the substep's start, as an offset into the step; sys.at(offset), where the system has it,
  // tells it the time of each stage's evaluation (moving walls).
  template <std::size_t N, bool H, class System>
  void rk4(OdeState& ode, const OdePair& hist, double t, double h, System& sys) {
    const std::size_t n = ode[0].value->size();
    Buffers& hb = history_buf;
    // k1 from the rates already at the start state.
    for (std::size_t b = 0; b < N; ++b) {
      buf[b].k = *ode[b].rate;
      buf[b].sum = buf[b].k;
    }
    if constexpr (H) {
      hb.k = *hist.rate;
      hb.sum = hb.k;
    }
    const double c[3] = {0.5 * h, 0.5 * h, h}, w[3] = {2.0, 2.0, 1.0};
    for (int s = 0; s < 3; ++s) {
      for (std::size_t i = 0; i < n; ++i)
        for (std::size_t b = 0; b < N; ++b)
          (*ode[b].value)[i] = buf[b].y0[i] + c[s] * buf[b].k[i];
      if constexpr (H)
        for (std::size_t i = 0; i < hb.y0.size(); ++i)
          (*hist.value)[i] = hb.y0[i] + c[s] * hb.k[i];
      at(sys, t + c[s]);
      sys();
      for (std::size_t i = 0; i < n; ++i)
        for (std::size_t b = 0; b < N; ++b) {
          buf[b].k[i] = (*ode[b].rate)[i];
          buf[b].sum[i] += w[s] * buf[b].k[i];
        }
      if constexpr (H)
        for (std::size_t i = 0; i < hb.y0.size(); ++i) {
          hb.k[i] = (*hist.rate)[i];
          hb.sum[i] += w[s] * hb.k[i];
        }
    }
    for (std::size_t i = 0; i < n; ++i)
      for (std::size_t b = 0; b < N; ++b)
        (*ode[b].value)[i] = buf[b].y0[i] + h / 6.0 * buf[b].sum[i];
    if constexpr (H)
      for (std::size_t i = 0; i < hb.y0.size(); ++i)
        (*hist.value)[i] = hb.y0[i] + h / 6.0 * hb.sum[i];
    at(sys, t + h);
    sys(); // rates at the end state (still frozen)
  }
  template <class System> static void at(System& sys, double offset) {
    if constexpr (requires { sys.at(offset); })
      sys.at(offset);
  }

  template <class System> void step(Particles& p, double dt, int /*threads*/, System&& sys) {
    OdeState ode = ode_pairs(p);
    if constexpr (requires { sys.carries_history(); })
      if (sys.carries_history()) {
        if (ode.size() == 3)
          step_with<3, true>(ode, dt, sys);
        else
          step_with<2, true>(ode, dt, sys);
        return;
      }
    if (ode.size() == 3)
      step_with<3, false>(ode, dt, sys);
    else
      step_with<2, false>(ode, dt, sys);
  }

  template <std::size_t N, bool H, class System>
  void step_with(OdeState& ode, double dt, System& sys) {
    double remaining = dt;
    bool first = true, settled = false;
    int stalled = 0; // events in a row found at the start of their substep
    while (remaining > 0.0) {
      sys.freeze();
      // On entry the rates are those of the touching set, which is the frozen one; after an
      // event they are the old set's and must be taken again.
      const double start = dt - remaining; // the substep's offset into the step
      if (!first) {
        at(sys, start);
        sys();
      }
      first = false;
      for (std::size_t b = 0; b < N; ++b) {
        buf[b].y0 = *ode[b].value;
        if (!ode[b].rate_is_a_value)
          buf[b].r0 = *ode[b].rate;
      }
      OdePair hist{};
      if constexpr (H) {
        hist = sys.history();
        history_buf.y0 = *hist.value;
        history_buf.r0 = *hist.rate;
      }
      const auto restart = [&] {
        for (std::size_t b = 0; b < N; ++b) {
          *ode[b].value = buf[b].y0;
          if (!ode[b].rate_is_a_value)
            *ode[b].rate = buf[b].r0;
        }
        if constexpr (H) {
          *hist.value = history_buf.y0;
          *hist.rate = history_buf.r0;
        }
      };
      rk4<N, H>(ode, hist, start, remaining, sys);
      if (!sys.changed()) {
        settled = true; // the frozen set is the touching set at the end: rates agree
        break;
      }
      double lo = 0.0, hi = remaining;
      while (hi - lo > 1e-13 * dt) {
        const double mid = 0.5 * (lo + hi);
        restart();
        rk4<N, H>(ode, hist, start, mid, sys);
        (sys.changed() ? hi : lo) = mid;
      }
      restart();
      rk4<N, H>(ode, hist, start, hi, sys); // just past the event, the old set continued across it
      // A set that changes again at once after every freeze (a contact whose mode flips
      // between sticking and sliding as soon as it is decided) would take ~1e13 substeps. After
      // kMaxStalledEvents such events in a row the rest of the step is taken with the set as
      // frozen now, its switch not located: first order at that contact, once.
      if (hi <= 2e-13 * dt) {
        if (++stalled >= kMaxStalledEvents) {
          ++unlocated_switches;
          restart();
          rk4<N, H>(ode, hist, start, remaining, sys);
          break;
        }
      } else {
        stalled = 0;
      }
      remaining -= hi;
      if (remaining <= 1e-13 * dt)
        break;
    }
    sys.unfreeze();
    if (!settled) {
      at(sys, dt);
      sys(); // rates of the touching set at the new state
    }
  }
};

// Calls f(Integrator{}) with the scheme of that kind: the one place a kind becomes a type.
template <class F> decltype(auto) with_integrator(IntegratorKind kind, F&& f) {
  switch (kind) {
  case IntegratorKind::SymplecticEuler:
    return f(SymplecticEuler{});
  case IntegratorKind::AdamsBashforthMfix:
    return f(AdamsBashforthMfix{});
  case IntegratorKind::EventRk4:
    return f(EventRk4{});
  case IntegratorKind::VelocityVerlet:
    break;
  }
  return f(VelocityVerlet{});
}

} // namespace vdem

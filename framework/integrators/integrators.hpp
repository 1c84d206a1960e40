#pragma once
// Time integrators as the reference codes use them (references.md section 3). Each talks to the
// particle state and a callback that re-evaluates accelerations at the current state (Chrono's
// state interface), never to walls or laws. On entry p.acceleration holds a(x_n, v_n); on exit
// it holds the accelerations at the new state.
#include "core/parallel.hpp"
#include "core/particles.hpp"

#include <vector>

namespace vdem {

// The three classic schemes are written once, as two stages per particle around the force
// evaluation: pre_force (kicks and drift from the accelerations at the start of the step) and
// post_force (what needs the new accelerations). step() runs them over all particles, with the
// force evaluation between; a scene without pair contacts runs them particle by particle in one
// fused pass instead (Engine), which gives the same numbers since each particle's forces then
// depend only on its own state. Particle loops go through for_each_index (core/parallel.hpp):
// on the engine's threads for many particles, in the same static blocks as the contact loop.
template <class Staged, class Evaluate>
void staged_step(Staged& integ, Particles& p, double dt, Evaluate&& evaluate) {
  integ.prepare(p);
  for_each_index(p.size(), [&](std::size_t i) {
    integ.pre_force(i, p.position[i], p.velocity[i], p.acceleration[i], dt);
  });
  evaluate();
  for_each_index(p.size(),
                 [&](std::size_t i) { integ.post_force(p.velocity[i], p.acceleration[i], dt); });
}

// What the staged schemes share: step() over all particles, and stages that do nothing unless
// the scheme says otherwise (a scheme's own prepare or post_force hides these).
template <class Scheme> struct Staged {
  static constexpr bool staged = true;
  void prepare(const Particles&) {}
  void post_force(Vec3&, const Vec3&, double) const {}
  template <class Evaluate> void step(Particles& p, double dt, Evaluate&& evaluate) {
    staged_step(static_cast<Scheme&>(*this), p, dt, evaluate);
  }
};

// Semi-implicit (symplectic) Euler, MFIX EULER: v += dt a(n); x += dt v(n+1).
struct SymplecticEuler : Staged<SymplecticEuler> {
  static constexpr const char* name = "symplectic_euler";
  void pre_force(std::size_t, Vec3& x, Vec3& v, const Vec3& a, double dt) const {
    v += dt * a;
    x += dt * v;
  }
};

// Velocity Verlet, LAMMPS/LIGGGHTS fix nve/sphere: half kick, drift, forces, half kick. The
// forces see the half-step velocity, as in those codes, so the dashpot is first order in dt.
struct VelocityVerlet : Staged<VelocityVerlet> {
  static constexpr const char* name = "velocity_verlet";
  void pre_force(std::size_t, Vec3& x, Vec3& v, const Vec3& a, double dt) const {
    v += 0.5 * dt * a;
    x += dt * v;
  }
  void post_force(Vec3& v, const Vec3& a, double dt) const { v += 0.5 * dt * a; }
};

// MFIX ADAMS_BASHFORTH: v(n+1) = v(n) + dt/2 (3 a(n) - a(n-1)); x(n+1) = x(n) + dt/2 (v(n) +
// v(n+1)); on the first step a(n-1) = a(n). Keeps a(n-1) as its own state.
struct AdamsBashforthMfix : Staged<AdamsBashforthMfix> {
  static constexpr const char* name = "adams_bashforth_mfix";
  std::vector<Vec3> previous_acceleration;

  void prepare(const Particles& p) {
    if (previous_acceleration.size() != p.size())
      previous_acceleration = p.acceleration; // first step: a(n-1) = a(n)
  }
  void pre_force(std::size_t i, Vec3& x, Vec3& v, const Vec3& a, double dt) {
    const double h = 0.5 * dt;
    const Vec3 v_old = v;
    v += h * (3.0 * a - previous_acceleration[i]);
    x += h * (v_old + v);
    previous_acceleration[i] = a;
  }
};

// Classic RK4 with contact events located inside the step. Contacts are frozen over each
// substep (the same set acts throughout, continued smoothly past zero overlap), so the forces
// are smooth and RK4 keeps its fourth order; when the touching set changes within a substep,
// the change is bracketed by bisection on the substep length to about 1e-13 of the step, the
// substep is taken to just past it, and the next one starts with the new set. Free flight
// under gravity is integrated exactly. Works for any number of particles and any law: the
// events are found from the contacts themselves (for pairs this needs a neighbour list with a
// skin, which compose gives it). Four force evaluations per step without an event, about 45
// RK4 substeps per event.
struct EventRk4 {
  static constexpr const char* name = "event_rk4";
  static constexpr bool staged = false;
  std::vector<Vec3> x0, v0, a0, kx, kv, ax, av; // kept between steps: no allocation per step

  template <class System> void rk4(Particles& p, double h, System& sys) {
    const std::size_t n = p.size();
    // k1 from the accelerations already at the start state.
    kx = p.velocity;
    kv = p.acceleration;
    ax = kx;
    av = kv;
    const double c[3] = {0.5 * h, 0.5 * h, h}, w[3] = {2.0, 2.0, 1.0};
    for (int s = 0; s < 3; ++s) {
      for (std::size_t i = 0; i < n; ++i) {
        p.position[i] = x0[i] + c[s] * kx[i];
        p.velocity[i] = v0[i] + c[s] * kv[i];
      }
      sys();
      for (std::size_t i = 0; i < n; ++i) {
        kx[i] = p.velocity[i];
        kv[i] = p.acceleration[i];
        ax[i] += w[s] * kx[i];
        av[i] += w[s] * kv[i];
      }
    }
    for (std::size_t i = 0; i < n; ++i) {
      p.position[i] = x0[i] + h / 6.0 * ax[i];
      p.velocity[i] = v0[i] + h / 6.0 * av[i];
    }
    sys(); // accelerations at the end state (still frozen)
  }

  template <class System> void step(Particles& p, double dt, System&& sys) {
    double remaining = dt;
    bool first = true, settled = false;
    while (remaining > 0.0) {
      sys.freeze();
      // On entry the accelerations are those of the touching set, which is the frozen one; after
      // an event they are the old set's and must be taken again.
      if (!first)
        sys();
      first = false;
      x0 = p.position;
      v0 = p.velocity;
      a0 = p.acceleration;
      const auto restart = [&] {
        p.position = x0;
        p.velocity = v0;
        p.acceleration = a0;
      };
      rk4(p, remaining, sys);
      if (!sys.changed()) {
        settled = true; // the frozen set is the touching set at the end: accelerations agree
        break;
      }
      double lo = 0.0, hi = remaining;
      while (hi - lo > 1e-13 * dt) {
        const double mid = 0.5 * (lo + hi);
        restart();
        rk4(p, mid, sys);
        (sys.changed() ? hi : lo) = mid;
      }
      restart();
      rk4(p, hi, sys); // just past the event, the old set continued across it
      remaining -= hi;
      if (remaining <= 1e-13 * dt)
        break;
    }
    sys.unfreeze();
    if (!settled)
      sys(); // accelerations of the touching set at the new state
  }
};

} // namespace vdem

#pragma once
// Time integrators as the reference codes use them (references.md section 3). Each talks to the
// particle state and a callback that re-evaluates accelerations at the current state (Chrono's
// state interface), never to walls or laws. On entry p.acceleration holds a(x_n, v_n); on exit
// it holds the accelerations at the new state.
#include "core/parallel.hpp"
#include "core/particles.hpp"

#include <vector>

namespace vdem {

// Particle loops go through for_each_index (core/parallel.hpp): on the engine's threads for many
// particles, in the same static blocks as the contact loop, so each core keeps its particles.

// Semi-implicit (symplectic) Euler, MFIX EULER: v += dt a(n); x += dt v(n+1).
struct SymplecticEuler {
  static constexpr const char* name = "symplectic_euler";
  template <class Evaluate> void step(Particles& p, double dt, Evaluate&& evaluate) {
    for_each_index(p.size(), [&](std::size_t i) {
      p.velocity[i] += dt * p.acceleration[i];
      p.position[i] += dt * p.velocity[i];
    });
    evaluate();
  }
};

// Velocity Verlet, LAMMPS/LIGGGHTS fix nve/sphere: half kick, drift, forces, half kick. The
// forces see the half-step velocity, as in those codes, so the dashpot is first order in dt.
struct VelocityVerlet {
  static constexpr const char* name = "velocity_verlet";
  template <class Evaluate> void step(Particles& p, double dt, Evaluate&& evaluate) {
    const double h = 0.5 * dt;
    for_each_index(p.size(), [&](std::size_t i) {
      p.velocity[i] += h * p.acceleration[i];
      p.position[i] += dt * p.velocity[i];
    });
    evaluate();
    for_each_index(p.size(), [&](std::size_t i) { p.velocity[i] += h * p.acceleration[i]; });
  }
};

// MFIX ADAMS_BASHFORTH: v(n+1) = v(n) + dt/2 (3 a(n) - a(n-1)); x(n+1) = x(n) + dt/2 (v(n) +
// v(n+1)); on the first step a(n-1) = a(n). Keeps a(n-1) as its own state.
struct AdamsBashforthMfix {
  static constexpr const char* name = "adams_bashforth_mfix";
  std::vector<Vec3> previous_acceleration;

  template <class Evaluate> void step(Particles& p, double dt, Evaluate&& evaluate) {
    if (previous_acceleration.size() != p.size())
      previous_acceleration = p.acceleration; // first step: a(n-1) = a(n)
    const double h = 0.5 * dt;
    for_each_index(p.size(), [&](std::size_t i) {
      const Vec3 v_old = p.velocity[i];
      p.velocity[i] += h * (3.0 * p.acceleration[i] - previous_acceleration[i]);
      p.position[i] += h * (v_old + p.velocity[i]);
      previous_acceleration[i] = p.acceleration[i];
    });
    evaluate();
  }
};

} // namespace vdem

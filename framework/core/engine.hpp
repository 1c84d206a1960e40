#pragma once
// The step loop, templated on the integrator and the force model so that both are fixed at
// compile time inside it. Checks after every step that the run is still physical and stops with
// an InstabilityError that says what went wrong.
#include "core/parallel.hpp"
#include "core/particles.hpp"

#include <fmt/format.h>

#include <cmath>
#ifdef _OPENMP
#include <omp.h>
#endif
#include <limits>
#include <stdexcept>
#include <string>

namespace vdem {

class InstabilityError : public std::runtime_error {
public:
  using std::runtime_error::runtime_error;
};

struct EngineLimits {
  // Kinetic energy above which the run is declared blown up, J (infinite = no check).
  double max_kinetic_energy = std::numeric_limits<double>::infinity();
  // A particle moving more than this many radii in one step stops the run: its contacts would be
  // resolved in a step or two, or missed (a particle passing through a wall).
  double max_travel_per_step = 0.5;
  // What the scene's stability assessment says (the limit, the step needed): added to messages.
  std::string advice;
};

template <class Integrator, class Forces> class Engine {
public:
  using integrator_type = Integrator;
  using forces_type = Forces;

  Engine(Particles particles, Forces forces, double dt, EngineLimits limits)
      : p_(std::move(particles)), forces_(std::move(forces)), dt_(dt), limits_(limits) {
    forces_.evaluate(p_);
  }

  // Advances to t_end (or until observer(*this) returns false after a step).
  template <class Observer> void run(double t_end, Observer&& observer) {
#ifdef _OPENMP
    if (p_.size() >= kParallelMinParticles)
      omp_set_num_threads(forces_.threads()); // every particle loop of this run uses these
#endif
    const long last = static_cast<long>(std::llround((t_end - t0_) / dt_));
    while (steps_ < last) {
      integrator_.step(p_, dt_, System{this});
      ++steps_;
      check_health();
      if (!observer(static_cast<const Engine&>(*this)))
        break;
    }
  }
  void run(double t_end) {
    run(t_end, [](const Engine&) { return true; });
  }

  double time() const {
    return t0_ + static_cast<double>(steps_) * dt_;
  }
  long steps() const {
    return steps_;
  }
  long force_evaluations() const { // after the initial one
    return evaluations_;
  }
  double dt() const {
    return dt_;
  }
  const Particles& particles() const {
    return p_;
  }
  const Forces& forces() const {
    return forces_;
  }
  static const char* integrator_name() {
    return Integrator::name;
  }

  double kinetic_energy() const {
    double e = 0.0;
    for (std::size_t i = 0; i < p_.size(); ++i)
      e += 0.5 * p_.mass[i] * p_.velocity[i].squaredNorm();
    return e;
  }

private:
  // What an integrator sees of the engine: called, it re-evaluates accelerations at the current
  // state; freeze / unfreeze / changed serve integrators that locate contact events.
  struct System {
    Engine* e;
    void operator()() const {
      e->forces_.evaluate(e->p_);
      ++e->evaluations_;
    }
    void freeze() const { e->forces_.freeze(e->p_); }
    void unfreeze() const { e->forces_.unfreeze(); }
    bool changed() const { return e->forces_.changed(e->p_); }
  };

  // One pass: a NaN or infinity anywhere in the state makes the kinetic energy non-finite.
  void check_health() const {
    double ke = 0.0, position_sum = 0.0, travel2 = 0.0; // travel: (|v| dt / r)^2
    const std::size_t n = p_.size();
    const double dt2 = dt_ * dt_;
    if (n >= kParallelMinParticles) {
#pragma omp parallel for schedule(static) reduction(+ : ke, position_sum) reduction(max : travel2)
      for (std::size_t i = 0; i < n; ++i) {
        const double v2 = p_.velocity[i].squaredNorm();
        ke += p_.mass[i] * v2;
        position_sum += p_.position[i].sum();
        travel2 = std::max(travel2, v2 * dt2 / (p_.radius[i] * p_.radius[i]));
      }
    } else {
      for (std::size_t i = 0; i < n; ++i) {
        const double v2 = p_.velocity[i].squaredNorm();
        ke += p_.mass[i] * v2;
        position_sum += p_.position[i].sum();
        travel2 = std::max(travel2, v2 * dt2 / (p_.radius[i] * p_.radius[i]));
      }
    }
    ke *= 0.5;
    if (!std::isfinite(ke) || !std::isfinite(position_sum))
      fail(first_non_finite(), true);
    if (travel2 > limits_.max_travel_per_step * limits_.max_travel_per_step)
      fail(fmt::format("a particle moves {:.3g} radii in one step (more than {}): fast impact, the "
                       "step must be below {:.4g} s for that speed",
                       std::sqrt(travel2), limits_.max_travel_per_step,
                       dt_ * limits_.max_travel_per_step / std::sqrt(travel2)));
    if (forces_.deepest_wall_overlap_ratio() >= 1.0)
      fail("a particle centre has crossed a wall (overlap >= radius): the step is too large for "
           "the contact stiffness or the impact speed");
    if (ke > limits_.max_kinetic_energy)
      fail(fmt::format("kinetic energy {:.6g} J exceeds the bound {:.6g} J (energy blow-up)", ke,
                       limits_.max_kinetic_energy),
           true);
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
  Forces forces_;
  Integrator integrator_;
  double dt_;
  double t0_ = 0.0;
  long steps_ = 0;
  long evaluations_ = 0;
  EngineLimits limits_;
};

} // namespace vdem

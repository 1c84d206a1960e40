#pragma once
// Composes a runnable simulation from a Scene: only what the scene declares is built. The
// integrator and the force model are picked here, once, as one alternative of a variant; callers
// std::visit it once per run and the step loop inside is fully typed.
#include "core/engine.hpp"
#include "core/scene.hpp"
#include "forces/contact_forces.hpp"
#include "forces/linear_spring_dashpot.hpp"
#include "integrators/integrators.hpp"

#include <variant>

namespace vdem {

template <bool WithPairs> using LsdForces = ContactForces<LinearSpringDashpot, WithPairs>;

using Simulation = std::variant<
    Engine<SymplecticEuler, LsdForces<false>>, Engine<SymplecticEuler, LsdForces<true>>,
    Engine<VelocityVerlet, LsdForces<false>>, Engine<VelocityVerlet, LsdForces<true>>,
    Engine<AdamsBashforthMfix, LsdForces<false>>, Engine<AdamsBashforthMfix, LsdForces<true>>>;

struct CollisionTimes {
  // Shortest collision time over the scene's particles (smallest mass), s; infinite if the
  // scene cannot have that kind of contact.
  double particle_wall;
  double particle_particle; // with m* = m/2 of the lightest particle
};

Particles make_particles(const Scene& scene);
CollisionTimes collision_times(const Scene& scene);
double resolve_time_step(const Scene& scene);
// Whether any two particles could ever touch: false for a single particle.
bool scene_has_pair_contacts(const Scene& scene);

Simulation compose(const Scene& scene);

} // namespace vdem

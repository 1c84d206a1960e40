#pragma once
// Composes a runnable simulation from a Scene: only what the scene declares is built. The
// integrator is the one compile-time choice (its per-particle stages inline into the loops), so
// a Simulation is one of four engines; the contact model and the neighbour search are chosen
// here too, once, and typed inside the engine's ForceField (contact/contact_forces.hpp).
// Callers std::visit the Simulation once per run.
#include "scene/properties.hpp"
#include "scene/scene.hpp"
#include "scene/stability.hpp"
#include "simulation/engine.hpp"

#include <memory>
#include <variant>

namespace vdem {

using Simulation = std::variant<Engine<SymplecticEuler>, Engine<VelocityVerlet>,
                                Engine<AdamsBashforthMfix>, Engine<EventRk4>>;

// The scene's forces: its contact model in the contact loops, its walls, gravity and search.
// dt is the step (over which a model with history advances it).
std::unique_ptr<ForceField> make_force_field(const Scene& scene, double dt);

// The bound on kinetic energy a healthy run of this scene stays below (EngineLimits).
double kinetic_energy_bound(const Scene& scene, const Particles& p, const ForceField& forces);

// Throws InputError for a scene its stability check refuses.
Simulation compose(const Scene& scene);

} // namespace vdem

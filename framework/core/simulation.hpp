#pragma once
// Composes a runnable simulation from a Scene: only what the scene declares is built. The
// integrator and the force model are picked here, once, as one alternative of a variant; callers
// std::visit it once per run and the step loop inside is fully typed.
#include "core/engine.hpp"
#include "core/scene.hpp"
#include "forces/contact_forces.hpp"
#include "forces/hertz.hpp"
#include "forces/linear_spring_dashpot.hpp"
#include "integrators/integrators.hpp"

#include <string>
#include <variant>
#include <vector>

namespace vdem {

template <class Search> using LsdForces = ContactForces<LinearSpringDashpot, Search>;
template <class Search> using HertzForces = ContactForces<Hertz, Search>;

// Every composition a scene can ask for: integrator x normal law x neighbour search.
template <class Integrator, template <class> class Forces>
using EnginesOf = std::variant<
    Engine<Integrator, Forces<NoPairSearch>>, Engine<Integrator, Forces<AllPairsSearch>>,
    Engine<Integrator, Forces<CellListSearch>>, Engine<Integrator, Forces<VerletListSearch>>>;

template <class... Vs> struct variant_cat;
template <class... A> struct variant_cat<std::variant<A...>> { using type = std::variant<A...>; };
template <class... A, class... B, class... Rest>
struct variant_cat<std::variant<A...>, std::variant<B...>, Rest...>
    : variant_cat<std::variant<A..., B...>, Rest...> {};

using Simulation = typename variant_cat<
    EnginesOf<SymplecticEuler, LsdForces>, EnginesOf<VelocityVerlet, LsdForces>,
    EnginesOf<AdamsBashforthMfix, LsdForces>, EnginesOf<EventRk4, LsdForces>,
    EnginesOf<SymplecticEuler, HertzForces>, EnginesOf<VelocityVerlet, HertzForces>,
    EnginesOf<AdamsBashforthMfix, HertzForces>, EnginesOf<EventRk4, HertzForces>>::type;

struct CollisionTimes {
  // Damped collision time of the scene's lightest particle, s (MFIX's TCOLL); infinite if the
  // scene cannot have that kind of contact.
  double particle_wall;
  double particle_particle; // with m* = m/2 of the lightest particle
  // The undamped half-periods pi/omega0 of the same contacts, which fraction_of_collision_time
  // uses (the damped ones grow without bound as e_n -> 0).
  double particle_wall_natural;
  double particle_particle_natural;
};

Particles make_particles(const Scene& scene);
CollisionTimes collision_times(const Scene& scene);
double resolve_time_step(const Scene& scene);
// Whether any two particles could ever touch: false for a single particle, or where the scene
// declares no neighbour search.
bool scene_has_pair_contacts(const Scene& scene);
// The search a scene gets: None for a single particle, otherwise what it asks for.
NeighborMethod resolve_neighbor_method(const Scene& scene);
double resolve_skin(const Scene& scene);
int resolve_threads(const Scene& scene);

// What the stability check finds wrong with a scene's step (empty: nothing). compose refuses
// such a scene under the Refuse policy; the command line prints them under Warn.
std::vector<std::string> stability_problems(const Scene& scene);

// Throws InputError for a scene its stability check refuses.
Simulation compose(const Scene& scene);

} // namespace vdem

#pragma once
// What follows from a scene without running it: its particles, the contacts it can have, the
// speeds they can reach, its collision times and time step, its search and threads.
#include "scene/scene.hpp"

namespace vdem {

Particles make_particles(const Scene& scene);

// Whether any two particles could ever touch: false for a single particle, or where the scene
// declares no neighbour search.
bool scene_has_pair_contacts(const Scene& scene);
// The search a scene gets: None for a single particle, otherwise what it asks for (event_rk4
// needs a list with a skin).
NeighborMethod resolve_neighbor_method(const Scene& scene);
double resolve_skin(const Scene& scene);
// The scene's thread count, or OpenMP's default where it gives none.
int resolve_threads(const Scene& scene);

// The fastest a particle can be moving when it meets a wall: its initial speed plus what it
// gains falling to the floor, sqrt(v0^2 + 2 g h), m/s.
double reachable_speed(const Scene& scene, const ParticleSpec& particle);

struct CollisionTimes {
  // Damped collision time of the scene's lightest particle, s (MFIX's TCOLL; linear
  // spring-dashpot only); infinite if the scene cannot have that kind of contact.
  double particle_wall;
  double particle_particle; // with m* = m/2 of the lightest particle
  // The shortest undamped half-period pi/omega0 of each kind of contact, as each law states it
  // (fraction_of_collision_time uses these: the damped ones grow without bound as e_n -> 0).
  double particle_wall_natural;
  double particle_particle_natural;
};
CollisionTimes collision_times(const Scene& scene);
double resolve_time_step(const Scene& scene);

} // namespace vdem

#pragma once
// What follows from a scene without running it: its particles, the contacts it can have, the
// speeds they can reach, its collision times and time step, its search and threads.
#include "contact/contact_law.hpp"
#include "scene/scene.hpp"

#include <limits>
#include <vector>

namespace vdem {

Particles make_particles(const Scene& scene);

// Whether any two particles could ever touch: false for a single particle, or where the scene
// declares no neighbour search.
bool scene_has_pair_contacts(const Scene& scene);
// Whether any contact at all is possible: walls, or pairs.
bool scene_has_contacts(const Scene& scene);
// Whether some wall moves as a whole (a motion: a piston, a vibrated floor, a turning mesh).
bool scene_has_moving_walls(const Scene& scene);
// Whether a wall moves, or a wall's surface does (a conveyor belt) where friction lets it drive
// particles: a source of energy, like a gas (frictionless, a surface moving in its plane does
// nothing).
bool scene_has_moving_surfaces(const Scene& scene);
// The search a scene gets: None for a single particle, otherwise what it asks for (event_rk4
// needs a list with a skin).
NeighborMethod resolve_neighbor_method(const Scene& scene);
double resolve_skin(const Scene& scene);
// The scene's thread count; where it gives none, OpenMP's count if OMP_NUM_THREADS is set, else
// one thread (a default that does not assume an idle machine). More than kMaxThreads, from the
// scene or the environment, is an InputError: OpenMP would try to start them all (100,000
// threads crash the process) and no machine runs a scene faster on more threads than that.
inline constexpr int kMaxThreads = 1024;
int resolve_threads(const Scene& scene);

// How far a particle of radius r starting at x0 can drop along gravity while its centre stays
// inside the walls (each plane keeps the centre at least r on its inner side), m: the largest
// g_hat . (x - x0) over that region. It is a linear programme, solved once per scene through its
// dual: the combinations of at most three wall normals that balance gravity (y >= 0,
// sum y_k n_k = -g_hat), each giving a bound linear in r. 0 without gravity; +infinity where the
// walls do not stop the fall (an inclined plane, gravity tilted over a floor, a chute), since
// the potential energy there is unbounded. Any wall orientation and gravity direction.
class FallBound {
public:
  explicit FallBound(const Scene& scene);
  double drop(const Vec3& x0, double r) const;
  bool bounded() const { return !bases_.empty() || g_ == 0.0; }
  // The drop before a particle's last possible wall contact: drop(), or where the planes do not
  // bound the fall, down to the lowest corner of any mesh (a particle further down can touch no
  // mesh, and no plane is below it). It bounds the speed at a contact, not the fall: a particle
  // may fall off a mesh's edge.
  double contact_drop(const Vec3& x0, double r) const;

private:
  struct Basis {
    double offset;     // -sum y_k (n_k . p_k), m
    double per_radius; // -sum y_k
  };
  std::vector<Basis> bases_;
  double mesh_lowest_ = -std::numeric_limits<double>::infinity(); // of down . x over mesh corners
  Vec3 down_ = Vec3::Zero();
  double g_ = 0.0;
};
double max_drop(const Scene& scene, const Vec3& x0, double r);

// The fastest a particle can be moving when it meets a wall: its initial speed plus what it
// gains dropping as far as the walls allow, sqrt(v0^2 + 2 g h), m/s. Where the drop is
// unbounded no speed bound exists before the run; the initial speed is returned, and the run's
// own travel check stops a particle that becomes too fast for the step. In a gas, which can
// also carry a particle along, at least |u| + max_slip_speed without contacts. With friction, the
// fastest moving wall surface's speed is added (a belt drives a particle up to it).
double reachable_speed(const Scene& scene, const FallBound& fall, const ParticleSpec& particle);
double reachable_speed(const Scene& scene, const ParticleSpec& particle);

// The contacts whose limits bound the scene's (its shortest collision times, its stiffest
// modes): each particle against the walls, and each pair of materials in the scene between the
// lightest particle of each (per material the lightest is also the smallest, so no other pair
// of those materials has a smaller m* or R*), at the fastest approach the scene allows.
// `possible` is false for the pairs of a scene whose particles never meet (MFIX's TCOLL still
// counts them).
struct LimitingContact {
  PairProperties pair;
  double impact_speed = 0.0; // m/s
  bool wall = false;
  bool possible = true;
};
std::vector<LimitingContact> limiting_contacts(const Scene& scene);
// The largest slip |u - v| a particle can have in the scene's gas (0 without one), m/s.
// Between contacts drag and net weight drive the slip towards the terminal slip speed w_t: its
// length grows only while it is below w_t (d|w|^2/dt <= 2 |w| (g' - drag(|w|)/m)), so it stays
// below max(|w0|, w_t). A contact can turn a particle round: where contacts are possible, the
// reachable speed (as without a gas) plus |u| is taken too.
double max_slip_speed(const Scene& scene, const FallBound& fall, const ParticleSpec& particle);

struct CollisionTimes {
  // Damped collision time of the scene's lightest particle, s (MFIX's TCOLL; linear
  // spring-dashpot only); infinite if the scene cannot have that kind of contact.
  double particle_wall;
  double particle_particle; // of the lightest pair of particles (m* = m/2 for one material)
  // The shortest undamped half-period pi/omega0 of each kind of contact, as each law states it
  // (fraction_of_collision_time uses these: the damped ones grow without bound as e_n -> 0).
  double particle_wall_natural;
  double particle_particle_natural;
};
CollisionTimes collision_times(const Scene& scene);
double resolve_time_step(const Scene& scene);

} // namespace vdem

#include "scene/properties.hpp"

#include "scene/contact_models.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <type_traits>

#ifdef _OPENMP
#include <omp.h>
#endif

namespace vdem {

Particles make_particles(const Scene& scene) {
  Particles p;
  int next_id = 0;
  for (const ParticleSpec& s : scene.particles)
    p.add(s.position, s.velocity, s.radius, scene.materials.at(s.material).density, s.material,
          next_id++);
  return p;
}

bool scene_has_pair_contacts(const Scene& scene) {
  return resolve_neighbor_method(scene) != NeighborMethod::None;
}

NeighborMethod resolve_neighbor_method(const Scene& scene) {
  if (scene.particles.size() <= 1 || scene.neighbor_search.method == NeighborMethod::None)
    return NeighborMethod::None;
  // Event location looks for contacts about to begin in the pair list: it needs a skin.
  if (scene.integrator == IntegratorKind::EventRk4)
    return NeighborMethod::VerletList;
  return scene.neighbor_search.method;
}

double resolve_skin(const Scene& scene) {
  if (scene.neighbor_search.skin >= 0.0)
    return scene.neighbor_search.skin;
  double r_max = 0.0;
  for (const ParticleSpec& p : scene.particles)
    r_max = std::max(r_max, p.radius);
  return 0.2 * r_max; // a tenth of the largest diameter, as the LAMMPS bench input uses
}

int resolve_threads(const Scene& scene) {
  if (scene.threads > 0)
    return scene.threads;
#ifdef _OPENMP
  return omp_get_max_threads();
#else
  return 1;
#endif
}

double reachable_speed(const Scene& scene, const ParticleSpec& ps) {
  const PlaneWall* floor = floor_wall(scene);
  const double fall = floor ? std::max(0.0, floor->signed_distance(ps.position) - ps.radius) : 0.0;
  return std::sqrt(ps.velocity.squaredNorm() + 2.0 * scene.gravity.norm() * fall);
}

CollisionTimes collision_times(const Scene& scene) {
  const double inf = std::numeric_limits<double>::infinity();
  CollisionTimes t{inf, inf, inf, inf};
  const Particles p = make_particles(scene);
  if (p.size() == 0)
    return t;
  const bool walls = !scene.walls.empty(), pairs = scene_has_pair_contacts(scene);
  double fastest = 0.0; // any two particles can meet at the sum of their speeds
  for (const ParticleSpec& ps : scene.particles)
    fastest = std::max(fastest, reachable_speed(scene, ps));
  with_contact_models(scene, [&](const auto& models) {
    for (std::size_t i = 0; i < p.size(); ++i) {
      const PairProperties wall{p.mass[i], p.radius[i], p.material[i], 0};
      const PairProperties self{0.5 * p.mass[i], 0.5 * p.radius[i], p.material[i], p.material[i]};
      if (walls)
        t.particle_wall_natural =
            std::min(t.particle_wall_natural,
                     models.wall.collision_time(wall, reachable_speed(scene, scene.particles[i])));
      if (pairs)
        t.particle_particle_natural =
            std::min(t.particle_particle_natural, models.pair.collision_time(self, 2.0 * fastest));
    }
    // MFIX's TCOLL: the damped duration of the lightest particle's linear contacts.
    if constexpr (std::is_same_v<std::decay_t<decltype(models.pair.normal)>, LinearSpringDashpot>) {
      const double m = *std::min_element(p.mass.begin(), p.mass.end());
      const LinearSpringDashpot& pw = models.wall.normal;
      const LinearSpringDashpot& pp = models.pair.normal;
      if (walls)
        t.particle_wall = collision_time(pw.k_n, pw.eta(m), m);
      t.particle_particle = collision_time(pp.k_n, pp.eta(0.5 * m), 0.5 * m);
    }
    return 0;
  });
  return t;
}

double resolve_time_step(const Scene& scene) {
  const TimeStepSpec& ts = scene.time_step;
  switch (ts.kind) {
  case TimeStepSpec::Kind::Value:
    return ts.value;
  case TimeStepSpec::Kind::MfixRule:
    return collision_times(scene).particle_particle / 50.0;
  case TimeStepSpec::Kind::FractionOfCollisionTime: {
    // The undamped half-period pi/omega0: the damped contact lasts longer (without bound as
    // e_n -> 0) while the stable step shrinks, so a rule on the damped time stops protecting
    // the run (doc/physics.md section 4).
    const CollisionTimes t = collision_times(scene);
    return ts.value * std::min(t.particle_wall_natural, t.particle_particle_natural);
  }
  }
  return ts.value;
}

} // namespace vdem

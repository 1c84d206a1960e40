#include "core/simulation.hpp"

#include <algorithm>
#include <array>
#include <limits>
#include <utility>

namespace vdem {

namespace {
constexpr std::array<std::pair<IntegratorKind, const char*>, 3> kIntegrators{{
    {IntegratorKind::SymplecticEuler, SymplecticEuler::name},
    {IntegratorKind::VelocityVerlet, VelocityVerlet::name},
    {IntegratorKind::AdamsBashforthMfix, AdamsBashforthMfix::name},
}};

double lightest_mass(const Particles& p) {
  return p.size() ? *std::min_element(p.mass.begin(), p.mass.end())
                  : std::numeric_limits<double>::infinity();
}

// Upper bound on the kinetic energy a healthy run can reach: the initial kinetic energy plus the
// potential energy released by falling to the lowest floor, with a factor 10 of margin. Without
// a floor under gravity the bound is not finite and the check is off.
EngineLimits make_limits(const Scene& scene, const Particles& p) {
  EngineLimits limits;
  double ke = 0.0;
  for (std::size_t i = 0; i < p.size(); ++i)
    ke += 0.5 * p.mass[i] * p.velocity[i].squaredNorm();
  const double g = scene.gravity.norm();
  double potential = 0.0;
  if (g > 0.0) {
    const Vec3 down = scene.gravity / g;
    const PlaneWall* floor = nullptr;
    for (const PlaneWall& w : scene.walls)
      if (w.normal.dot(down) < -0.999)
        floor = &w;
    if (!floor)
      return limits;
    for (std::size_t i = 0; i < p.size(); ++i)
      potential += p.mass[i] * g * std::max(0.0, floor->signed_distance(p.position[i]));
  }
  const double bound = 10.0 * (ke + potential);
  if (bound > 0.0)
    limits.max_kinetic_energy = bound;
  return limits;
}

template <class Integrator, bool WithPairs>
Simulation build(const Scene& scene, Particles particles, double dt) {
  const ContactModel& c = scene.contact;
  const auto pair = LinearSpringDashpot::from_restitution(c.k_n, c.e_n, c.end_of_contact);
  const auto wall = LinearSpringDashpot::from_restitution(c.k_n_wall, c.e_n_wall, c.end_of_contact);
  EngineLimits limits = make_limits(scene, particles);
  return Engine<Integrator, LsdForces<WithPairs>>(
      std::move(particles), LsdForces<WithPairs>(pair, wall, scene.walls, scene.gravity), dt,
      limits);
}

template <class Integrator>
Simulation build(const Scene& scene, Particles particles, double dt, bool pairs) {
  return pairs ? build<Integrator, true>(scene, std::move(particles), dt)
               : build<Integrator, false>(scene, std::move(particles), dt);
}
} // namespace

const char* to_string(IntegratorKind k) {
  for (const auto& [kind, name] : kIntegrators)
    if (kind == k)
      return name;
  return "?";
}

std::optional<IntegratorKind> integrator_from_string(const std::string& name) {
  for (const auto& [kind, n] : kIntegrators)
    if (name == n)
      return kind;
  return std::nullopt;
}

std::vector<std::string> integrator_names() {
  std::vector<std::string> names;
  for (const auto& [kind, n] : kIntegrators)
    names.emplace_back(n);
  return names;
}

Particles make_particles(const Scene& scene) {
  Particles p;
  int next_id = 0;
  for (const ParticleSpec& s : scene.particles)
    p.add(s.position, s.velocity, s.radius, scene.materials.at(s.material).density, s.material,
          next_id++);
  return p;
}

CollisionTimes collision_times(const Scene& scene) {
  const double m = lightest_mass(make_particles(scene));
  const ContactModel& c = scene.contact;
  CollisionTimes t{std::numeric_limits<double>::infinity(),
                   std::numeric_limits<double>::infinity()};
  if (!std::isfinite(m))
    return t;
  if (!scene.walls.empty())
    t.particle_wall =
        collision_time(c.k_n_wall, damping_from_restitution(c.e_n_wall, m, c.k_n_wall), m);
  const double m_pp = 0.5 * m;
  t.particle_particle = collision_time(c.k_n, damping_from_restitution(c.e_n, m_pp, c.k_n), m_pp);
  return t;
}

bool scene_has_pair_contacts(const Scene& scene) {
  return scene.particles.size() > 1;
}

double resolve_time_step(const Scene& scene) {
  const TimeStepSpec& ts = scene.time_step;
  const CollisionTimes t = collision_times(scene);
  switch (ts.kind) {
  case TimeStepSpec::Kind::Value:
    return ts.value;
  case TimeStepSpec::Kind::MfixRule:
    return t.particle_particle / 50.0;
  case TimeStepSpec::Kind::FractionOfCollisionTime: {
    const double shortest = scene_has_pair_contacts(scene)
                                ? std::min(t.particle_wall, t.particle_particle)
                                : t.particle_wall;
    return ts.value * shortest;
  }
  }
  return ts.value;
}

Simulation compose(const Scene& scene) {
  Particles particles = make_particles(scene);
  const double dt = resolve_time_step(scene);
  const bool pairs = scene_has_pair_contacts(scene);
  switch (scene.integrator) {
  case IntegratorKind::SymplecticEuler:
    return build<SymplecticEuler>(scene, std::move(particles), dt, pairs);
  case IntegratorKind::VelocityVerlet:
    return build<VelocityVerlet>(scene, std::move(particles), dt, pairs);
  case IntegratorKind::AdamsBashforthMfix:
    return build<AdamsBashforthMfix>(scene, std::move(particles), dt, pairs);
  }
  return build<VelocityVerlet>(scene, std::move(particles), dt, pairs);
}

} // namespace vdem

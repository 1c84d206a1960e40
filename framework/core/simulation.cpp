#include "core/simulation.hpp"

#include "core/stability.hpp"
#include "io/yaml_reader.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <limits>
#include <utility>

namespace vdem {

namespace {
constexpr std::array<std::pair<IntegratorKind, const char*>, 4> kIntegrators{{
    {IntegratorKind::SymplecticEuler, SymplecticEuler::name},
    {IntegratorKind::VelocityVerlet, VelocityVerlet::name},
    {IntegratorKind::AdamsBashforthMfix, AdamsBashforthMfix::name},
    {IntegratorKind::EventRk4, EventRk4::name},
}};

// The names scene files and `vdem bench` use (the searches' own names, and "none").
constexpr std::array<std::pair<NeighborMethod, const char*>, 4> kNeighborMethods{{
    {NeighborMethod::None, NoPairSearch::name},
    {NeighborMethod::AllPairs, AllPairsBuild::name},
    {NeighborMethod::CellList, CellListBuild::name},
    {NeighborMethod::VerletList, VerletListSearch::name},
}};

double lightest_mass(const Particles& p) {
  return p.size() ? *std::min_element(p.mass.begin(), p.mass.end())
                  : std::numeric_limits<double>::infinity();
}

// Energy stored in a contact of overlap delta: k delta^2 / 2 (LSD), (8/15) E* sqrt(R*) delta^(5/2)
// (Hertz, E* from the law's table).
double stored_energy(const LinearSpringDashpot& law, double delta, double, int, int) {
  return 0.5 * law.k_n * delta * delta;
}
double stored_energy(const Hertz& law, double delta, double r_eff, int a, int b) {
  return 8.0 / 15.0 * law.estar[static_cast<std::size_t>(a * law.stride + b)] * std::sqrt(r_eff) *
         std::pow(delta, 2.5);
}

// Upper bound on the kinetic energy a healthy run can reach: the initial kinetic energy, the
// energy stored in contacts that start compressed, and the potential energy released by falling
// to the lowest floor. Contacts only dissipate or store energy, so a physical run stays below
// it; the 25 % margin lets MFIX's Adams-Bashforth, which gains about 7 % over 1000 elastic
// bounces at MFIX's step (STAB_ELASTIC), run, while a growing instability is caught early.
// Without a floor under gravity the bound is not finite and the check is off.
template <class Law>
EngineLimits make_limits(const Scene& scene, const Particles& p, const std::pair<Law, Law>& laws) {
  EngineLimits limits;
  double energy = 0.0;
  for (std::size_t i = 0; i < p.size(); ++i) {
    energy += 0.5 * p.mass[i] * p.velocity[i].squaredNorm();
    for (const PlaneWall& w : scene.walls)
      if (const double d = w.overlap(p.position[i], p.radius[i]); d > 0.0)
        energy += stored_energy(laws.second, d, p.radius[i], p.material[i], 0);
  }
  if (p.size() > 1) {
    CellGrid grid;
    HalfList list;
    build_half_list(p, 0.0, grid, list);
    for (std::size_t i = 0; i < p.size(); ++i)
      for (std::uint32_t k = list.offsets[i]; k < list.offsets[i + 1]; ++k) {
        const std::uint32_t j = list.neighbors[k];
        const double d = p.radius[i] + p.radius[j] - (p.position[i] - p.position[j]).norm();
        const double r_eff = p.radius[i] * p.radius[j] / (p.radius[i] + p.radius[j]);
        energy += stored_energy(laws.first, d, r_eff, p.material[i], p.material[j]);
      }
  }
  const double g = scene.gravity.norm();
  if (g > 0.0) {
    const PlaneWall* floor = floor_wall(scene);
    if (!floor)
      return limits;
    for (std::size_t i = 0; i < p.size(); ++i)
      energy += p.mass[i] * g * std::max(0.0, floor->signed_distance(p.position[i]));
  }
  if (energy > 0.0)
    limits.max_kinetic_energy = 1.25 * energy;
  return limits;
}

// The laws of a scene: one for pairs, one for walls.
std::pair<LinearSpringDashpot, LinearSpringDashpot> lsd_laws(const Scene& scene) {
  const ContactModel& c = scene.contact;
  return {LinearSpringDashpot::from_restitution(c.k_n, c.e_n, c.end_of_contact),
          LinearSpringDashpot::from_restitution(c.k_n_wall, c.e_n_wall, c.end_of_contact)};
}

std::pair<Hertz, Hertz> hertz_laws(const Scene& scene) {
  const ContactModel& c = scene.contact;
  const auto& mats = scene.materials;
  const int nm = static_cast<int>(mats.size());
  Hertz pair{{}, nm, Hertz::damping_factor_from_restitution(c.e_n), c.end_of_contact};
  Hertz wall{{}, 1, Hertz::damping_factor_from_restitution(c.e_n_wall), c.end_of_contact};
  for (const Material& a : mats) {
    for (const Material& b : mats)
      pair.estar.push_back(
          effective_modulus(a.youngs_modulus, a.poisson_ratio, b.youngs_modulus, b.poisson_ratio));
    wall.estar.push_back(effective_modulus(a.youngs_modulus, a.poisson_ratio, c.wall_youngs_modulus,
                                           c.wall_poisson_ratio));
  }
  return {pair, wall};
}

template <class Integrator, class Law, class Search>
Simulation build(const Scene& scene, Particles particles, double dt,
                 const std::pair<Law, Law>& laws, Search search) {
  EngineLimits limits = make_limits(scene, particles, laws);
  if (const StepAssessment a = assess_time_step(scene); a.applies)
    limits.advice = a.describe(scene);
  return Engine<Integrator, ContactForces<Law, Search>>(
      std::move(particles),
      ContactForces<Law, Search>(laws.first, laws.second, scene.walls, scene.gravity,
                                 std::move(search), resolve_threads(scene)),
      dt, limits);
}

template <class Integrator, class Law>
Simulation build(const Scene& scene, Particles particles, double dt,
                 const std::pair<Law, Law>& laws) {
  switch (resolve_neighbor_method(scene)) {
  case NeighborMethod::None:
    return build<Integrator>(scene, std::move(particles), dt, laws, NoPairSearch{});
  case NeighborMethod::AllPairs:
    return build<Integrator>(scene, std::move(particles), dt, laws, AllPairsSearch{});
  case NeighborMethod::CellList:
    return build<Integrator>(scene, std::move(particles), dt, laws, CellListSearch{});
  case NeighborMethod::VerletList:
    break;
  }
  return build<Integrator>(scene, std::move(particles), dt, laws,
                           VerletListSearch(resolve_skin(scene)));
}

template <class Integrator> Simulation build(const Scene& scene, Particles particles, double dt) {
  if (scene.contact.law == NormalLaw::Hertz)
    return build<Integrator>(scene, std::move(particles), dt, hertz_laws(scene));
  return build<Integrator>(scene, std::move(particles), dt, lsd_laws(scene));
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

std::optional<NeighborMethod> neighbor_method_from_string(const std::string& name) {
  for (const auto& [method, n] : kNeighborMethods)
    if (name == n)
      return method;
  return std::nullopt;
}

std::string neighbor_method_names() {
  std::string names;
  for (const auto& [method, n] : kNeighborMethods)
    names += (names.empty() ? "" : ", ") + std::string(n);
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
  const double inf = std::numeric_limits<double>::infinity();
  CollisionTimes t{inf, inf, inf, inf};
  if (!std::isfinite(m) || c.law != NormalLaw::LinearSpringDashpot)
    return t; // Hertz: the duration depends on the impact speed
  if (!scene.walls.empty()) {
    t.particle_wall =
        collision_time(c.k_n_wall, damping_from_restitution(c.e_n_wall, m, c.k_n_wall), m);
    t.particle_wall_natural = collision_time(c.k_n_wall, 0.0, m);
  }
  const double m_pp = 0.5 * m;
  t.particle_particle = collision_time(c.k_n, damping_from_restitution(c.e_n, m_pp, c.k_n), m_pp);
  t.particle_particle_natural = collision_time(c.k_n, 0.0, m_pp);
  return t;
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

double resolve_time_step(const Scene& scene) {
  const TimeStepSpec& ts = scene.time_step;
  const CollisionTimes t = collision_times(scene);
  switch (ts.kind) {
  case TimeStepSpec::Kind::Value:
    return ts.value;
  case TimeStepSpec::Kind::MfixRule:
    return t.particle_particle / 50.0;
  case TimeStepSpec::Kind::FractionOfCollisionTime: {
    // The undamped half-period pi/omega0: the damped contact lasts longer (without bound as
    // e_n -> 0) while the stable step shrinks, so a rule on the damped time stops protecting
    // the run (references.md section 4).
    const double shortest = scene_has_pair_contacts(scene)
                                ? std::min(t.particle_wall_natural, t.particle_particle_natural)
                                : t.particle_wall_natural;
    return ts.value * shortest;
  }
  }
  return ts.value;
}

std::vector<std::string> stability_problems(const Scene& scene) {
  std::vector<std::string> problems;
  if (const StepAssessment a = assess_time_step(scene); !a.stable())
    problems.push_back("unstable step: " + a.describe(scene));
  if (const double travel = max_travel_per_step(scene); travel > kMaxTravelPerStep)
    problems.push_back(fmt::format(
        "fast impact: a particle can move {:.3g} radii in one step (more than {}), from its "
        "initial speed and its fall to the floor: the step must be below {:.4g} s",
        travel, kMaxTravelPerStep, resolve_time_step(scene) * kMaxTravelPerStep / travel));
  return problems;
}

Simulation compose(const Scene& scene) {
  if (scene.stability_check == Scene::StabilityPolicy::Refuse)
    if (const auto problems = stability_problems(scene); !problems.empty())
      throw InputError(scene.source, "time_step",
                       problems.front() + " (stability_check: warn or off runs it anyway)");
  Particles particles = make_particles(scene);
  const double dt = resolve_time_step(scene);
  switch (scene.integrator) {
  case IntegratorKind::SymplecticEuler:
    return build<SymplecticEuler>(scene, std::move(particles), dt);
  case IntegratorKind::VelocityVerlet:
    return build<VelocityVerlet>(scene, std::move(particles), dt);
  case IntegratorKind::AdamsBashforthMfix:
    return build<AdamsBashforthMfix>(scene, std::move(particles), dt);
  case IntegratorKind::EventRk4:
    return build<EventRk4>(scene, std::move(particles), dt);
  }
  return build<VelocityVerlet>(scene, std::move(particles), dt);
}

} // namespace vdem

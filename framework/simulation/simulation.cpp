#include "simulation/simulation.hpp"

#include "scene/contact_models.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <limits>

namespace vdem {

// The contact loops for the models scenes can declare are compiled once, here.
template class ContactForces<LsdModel>;
template class ContactForces<HertzModel>;
template class ContactForces<LsdTableModel>;
template class ContactForces<HertzTableModel>;
template class ContactForces<LsdFrictionModel>;
template class ContactForces<HertzMindlinModel>;
template class ContactForces<LsdFrictionTableModel>;
template class ContactForces<HertzMindlinTableModel>;
template class ContactForces<LsdFrictionRollingModel>;
template class ContactForces<HertzMindlinRollingModel>;
template class ContactForces<LsdFrictionRollingTableModel>;
template class ContactForces<HertzMindlinRollingTableModel>;

std::unique_ptr<ForceField> make_force_field(const Scene& scene, double dt) {
  return with_contact_models(scene, [&](auto models) -> std::unique_ptr<ForceField> {
    using Model = decltype(models.pair);
    auto forces = std::make_unique<ContactForces<Model>>(
        std::move(models.pair), std::move(models.wall), scene.walls, scene.gravity,
        make_neighbor_search(resolve_neighbor_method(scene), resolve_skin(scene)),
        resolve_threads(scene), dt);
    if (!scene.cylinders.empty())
      forces->set_cylinders(scene.cylinders);
    if (!scene.meshes.empty())
      forces->set_meshes(scene.meshes);
    if (scene.periodic.any())
      forces->set_periodic(scene.periodic);
    return forces;
  });
}

// Twice the energy available to a healthy run: the initial kinetic energy, the energy stored
// in contacts that start compressed, and the potential energy released by dropping as far as
// the walls allow (max_drop, for any wall orientation and gravity direction). Contacts only
// dissipate or store energy, so a physical run stays below the available energy itself; an
// integrator's own energy drift (MFIX's Adams-Bashforth gains about 7 % over 1000 elastic
// bounces at MFIX's step, STAB_ELASTIC) is what the verification cases measure, not what this
// check is for. An instability grows geometrically, so doubling the bound delays its detection
// by only log 2 / log(rho) steps, while no physical run can reach it. Where the walls do not
// stop a fall (an inclined plane, tilted gravity, a chute) no bound exists and the check is
// off; the other checks (non-finite state, travel per step, a centre through a wall) remain.
// A gas is a source of energy too (an updraft lifts particles), and so is a moving wall surface
// (a belt drives what it carries, for as long as it runs): with either the check is off, and
// with a plate, whose opening lets particles fall further than its plane bounds.
double kinetic_energy_bound(const Scene& scene, const Particles& p, const ForceField& forces) {
  const double inf = std::numeric_limits<double>::infinity();
  if (scene.gas || scene_has_moving_surfaces(scene) ||
      std::any_of(scene.walls.begin(), scene.walls.end(),
                  [](const PlaneWall& w) { return w.opening > 0.0; }))
    return inf;
  double energy = forces.normal_contact_energy(p);
  const double g = scene.gravity.norm();
  const FallBound fall(scene);
  for (std::size_t i = 0; i < p.size(); ++i) {
    energy += 0.5 * p.mass[i] * p.velocity[i].squaredNorm();
    if (p.rotates()) // a spin can turn into translation through friction
      energy += 0.5 * p.angular_velocity[i].squaredNorm() / p.inv_inertia[i];
    const double drop = fall.drop(p.position[i], p.radius[i]);
    if (std::isinf(drop))
      return inf;
    energy += p.mass[i] * g * drop;
  }
  return energy > 0.0 ? 2.0 * energy : inf;
}

Simulation compose(const Scene& scene) {
  if (scene.stability_check == Scene::StabilityPolicy::Refuse)
    if (const auto problems = stability_problems(scene); !problems.empty())
      throw InputError(scene.source, "time_step",
                       problems.front() + " (stability_check: warn or off runs it anyway)");
  // The step first: its search for the limiting contacts builds particles and a list of its
  // own, freed before the run's are (a million spheres: some 100 MB less at the peak).
  const double dt = resolve_time_step(scene);
  Particles particles = make_particles(scene);
  std::unique_ptr<ForceField> forces = make_force_field(scene, dt);
  if (scene.energy) {
    if (scene.gas)
      throw InputError(scene.source, "energy",
                       "the energy balance does not include the work of a gas");
    if (forces->has_history() && scene.integrator == IntegratorKind::EventRk4)
      throw InputError(scene.source, "energy",
                       "the energy balance does not follow event_rk4's contact history "
                       "(its stages carry it, the accounting sees none); choose another "
                       "integrator, or energy: false");
    forces->enable_energy_accounting();
  }
  // event_rk4 integrates the contacts' histories with its stages: the tangential displacement
  // and EPSD's rolling spring, each with its switches located as events (doc/physics.md
  // section 3); model A's torque has no state and is evaluated as it is at each stage.
  if (forces->has_history() && scene.integrator == IntegratorKind::EventRk4)
    forces->carry_history_in_integrator();
  if (forces->exerts_torque()) {
    particles.enable_rotation();
    for (std::size_t i = 0; i < scene.particles.size(); ++i)
      particles.angular_velocity[i] = scene.particles[i].angular_velocity;
  }
  EngineLimits limits;
  limits.max_kinetic_energy = kinetic_energy_bound(scene, particles, *forces);
  // The travel check guards contact resolution: without any possible contact a long step
  // resolves nothing less (a particle settling in a gas moves many radii per step).
  if (!scene_has_contacts(scene))
    limits.max_travel_per_step = std::numeric_limits<double>::infinity();
  if (const StepAssessment a = assess_time_step(scene); a.applies)
    limits.advice = a.describe(scene);
  if (const DragAssessment a = assess_drag_step(scene); a.applies)
    limits.advice += (limits.advice.empty() ? "" : "; ") + a.describe(scene);
  std::optional<UniformGas> gas;
  if (scene.gas)
    gas.emplace(*scene.gas, scene.gravity, particles);
  Simulation sim = with_integrator(scene.integrator, [&](auto integrator) -> Simulation {
    using I = decltype(integrator);
    return Simulation(std::in_place_type<Engine<I>>, std::move(particles), std::move(forces), dt,
                      limits, std::move(gas));
  });
  if (!scene.outlets.empty())
    std::visit([&](auto& e) { e.set_outlets(scene.outlets); }, sim);
  return sim;
}

} // namespace vdem

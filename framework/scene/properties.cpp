#include "scene/properties.hpp"

#include "scene/contact_models.hpp"

#include "base/errors.hpp"

#include <Eigen/QR>
#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <initializer_list>
#include <limits>
#include <type_traits>

#ifdef _OPENMP
#include <omp.h>
#endif

namespace vdem {

Particles make_particles(const Scene& scene) {
  Particles p;
  p.reserve(scene.particles.size());
  int next_id = 0;
  for (const ParticleSpec& s : scene.particles) {
    p.add(s.position, s.velocity, s.radius, scene.materials.at(s.material).density, s.material,
          next_id++);
    if (s.fixed)
      p.fix(p.size() - 1);
  }
  if (scene.periodic.any()) // each particle starts inside the box
    scene.periodic.wrap_all(p);
  return p;
}

bool scene_has_pair_contacts(const Scene& scene) {
  return resolve_neighbor_method(scene) != NeighborMethod::None;
}

bool scene_has_contacts(const Scene& scene) {
  return !scene.walls.empty() || !scene.cylinders.empty() || !scene.meshes.empty() ||
         scene_has_pair_contacts(scene);
}

bool scene_has_moving_walls(const Scene& scene) {
  return std::any_of(scene.walls.begin(), scene.walls.end(),
                     [](const PlaneWall& w) { return w.motion.moves(); }) ||
         std::any_of(scene.cylinders.begin(), scene.cylinders.end(),
                     [](const CylinderWall& c) { return c.motion.moves(); }) ||
         std::any_of(scene.meshes.begin(), scene.meshes.end(),
                     [](const TriangleMesh& m) { return m.motion.moves(); });
}

bool scene_has_moving_surfaces(const Scene& scene) {
  return scene_has_moving_walls(scene) ||
         (scene.contact.tangential.law != TangentialLaw::None &&
          (std::any_of(scene.walls.begin(), scene.walls.end(),
                       [](const PlaneWall& w) { return w.surface_velocity != Vec3::Zero(); }) ||
           std::any_of(scene.cylinders.begin(), scene.cylinders.end(),
                       [](const CylinderWall& c) { return c.angular_velocity != 0.0; })));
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

// One thread unless asked: on a shared machine, OpenMP threads that spin at barriers while the
// other core is busy make a threaded run several times slower than one thread (4x on the
// settling bed with one core busy, tools/bench/threads_under_load.py), so no default may assume
// an idle machine. More threads come from the scene (`threads:`) or from OMP_NUM_THREADS.
int resolve_threads(const Scene& scene) {
  if (scene.threads > kMaxThreads)
    throw InputError(
        scene.source, "threads",
        fmt::format("{} is more than the {} threads a run may use", scene.threads, kMaxThreads));
  if (scene.threads > 0)
    return scene.threads;
#ifdef _OPENMP
  if (const char* n = std::getenv("OMP_NUM_THREADS"); n && *n) {
    const int t = omp_get_max_threads();
    if (t > kMaxThreads)
      throw InputError(scene.source, "OMP_NUM_THREADS (environment)",
                       fmt::format("{} is more than the {} threads a run may use", t, kMaxThreads));
    return t;
  }
#endif
  return 1;
}

FallBound::FallBound(const Scene& scene) {
  g_ = scene.gravity.norm();
  if (!(g_ > 0.0))
    return;
  down_ = scene.gravity / g_;
  // Primal: maximise down . x subject to n_k . x >= n_k . p_k + r. Dual: minimise
  // -sum y_k (n_k . p_k + r) subject to sum y_k n_k = -down, y >= 0; its optimum is at a basic
  // solution, with at most three walls. No feasible y: the drop is unbounded.
  // A plate (a plane with an opening) counts as its plane: what hits its face has fallen at most
  // that far. What falls through its opening falls further: the kinetic-energy bound, which
  // would need that drop, is off in a scene with a plate (kinetic_energy_bound).
  // A moving wall (a motion) bounds the fall as it stands at t = 0 less the farthest its
  // vibration takes it out of the domain, unless its steady velocity takes it away (a plane
  // receding along its normal): a plane moving in its own plane, or into the domain, still does.
  std::vector<PlaneWall> w;
  for (PlaneWall p : scene.walls)
    if (!(p.motion.velocity.dot(p.normal) < 0.0)) {
      p.point -= p.motion.amplitude.norm() * p.normal;
      w.push_back(p);
    }
  const std::size_t nw = w.size();
  const auto consider = [&](std::initializer_list<std::size_t> set) {
    Eigen::Matrix3Xd n(3, static_cast<Eigen::Index>(set.size()));
    Eigen::Index c = 0;
    for (std::size_t k : set)
      n.col(c++) = w[k].normal;
    const Eigen::VectorXd y = n.colPivHouseholderQr().solve(-down_);
    if ((n * y + down_).norm() > 1e-9 || (y.array() < -1e-12).any())
      return; // these walls cannot balance gravity
    Basis b{0.0, 0.0};
    c = 0;
    for (std::size_t k : set) {
      b.offset -= y[c] * w[k].normal.dot(w[k].point);
      b.per_radius -= y[c++];
    }
    bases_.push_back(b);
  };
  for (std::size_t a = 0; a < nw; ++a) {
    consider({a});
    for (std::size_t b = a + 1; b < nw; ++b) {
      consider({a, b});
      for (std::size_t c = b + 1; c < nw; ++c)
        consider({a, b, c});
    }
  }
  // A drum or pipe across gravity bounds the fall by itself: down . x <= down . c + R - r. (Any
  // bound is an upper bound on the drop; the least of them is taken.)
  for (const CylinderWall& c : scene.cylinders)
    if (c.inside && std::abs(c.axis.dot(down_)) < 1e-12 && !(c.motion.velocity.dot(down_) > 0.0))
      bases_.push_back({down_.dot(c.point) + c.radius + c.motion.amplitude.norm(), -1.0});
  for (const TriangleMesh& m : scene.meshes) {
    if (m.motion.velocity.dot(down_) > 0.0) // sinking: no bound
      continue;
    const double shake = m.motion.amplitude.norm();
    for (const Vec3& v : m.vertices)
      mesh_lowest_ =
          std::max(mesh_lowest_, m.motion.rotates() ? down_.dot(m.motion.center) +
                                                          (v - m.motion.center).norm() + shake
                                                    : down_.dot(v) + shake);
  }
}

double FallBound::contact_drop(const Vec3& x0, double r) const {
  const double d = drop(x0, r);
  if (!std::isinf(d) || std::isinf(mesh_lowest_))
    return d;
  return std::max(0.0, mesh_lowest_ + r - down_.dot(x0));
}

double FallBound::drop(const Vec3& x0, double r) const {
  if (g_ == 0.0)
    return 0.0;
  double lowest = std::numeric_limits<double>::infinity(); // of down . x
  for (const Basis& b : bases_)
    lowest = std::min(lowest, b.offset + b.per_radius * r);
  return std::isinf(lowest) ? lowest : std::max(0.0, lowest - down_.dot(x0));
}

double max_drop(const Scene& scene, const Vec3& x0, double r) {
  return FallBound(scene).drop(x0, r);
}

namespace {
double falling_speed(const Scene& scene, const FallBound& fall, const ParticleSpec& ps) {
  const double drop = fall.contact_drop(ps.position, ps.radius);
  const double h = std::isfinite(drop) ? drop : 0.0;
  // A spin's energy may turn into translation through friction: (1/2) I w^2 = (1/2) m (0.4 r^2
  // w^2).
  return std::sqrt(ps.velocity.squaredNorm() +
                   0.4 * ps.radius * ps.radius * ps.angular_velocity.squaredNorm() +
                   2.0 * scene.gravity.norm() * h);
}
// The slip a particle can reach between contacts: max(|w0|, w_t).
double free_slip_speed(const Scene& scene, const ParticleSpec& ps) {
  const GasSpec& gas = *scene.gas;
  const double density = scene.materials.at(ps.material).density;
  return std::max((gas.velocity - ps.velocity).norm(),
                  terminal_slip_speed(gas, 2.0 * ps.radius, density, scene.gravity.norm()));
}

// The fastest wall surface where friction lets it drive particles (a belt): a particle set down
// on it reaches its speed, on top of what it can reach by falling.
double belt_speed(const Scene& scene) {
  if (scene.contact.tangential.law == TangentialLaw::None)
    return 0.0;
  double u = 0.0;
  for (const PlaneWall& w : scene.walls)
    u = std::max(u, w.surface_velocity.norm());
  for (const CylinderWall& c : scene.cylinders)
    u = std::max(u, std::abs(c.angular_velocity) * c.radius);
  return u;
}
// The fastest point of a moving wall (a motion), m/s: a wall that hits a particle sends it off
// at up to twice its speed, and meets it at up to its speed on top of the particle's.
double wall_speed(const Scene& scene) {
  double u = 0.0;
  for (const PlaneWall& w : scene.walls)
    u = std::max(u, w.motion.max_speed(0.0));
  for (const CylinderWall& c : scene.cylinders)
    u = std::max(u, c.motion.max_speed(0.0));
  for (const TriangleMesh& m : scene.meshes) {
    double reach = 0.0;
    for (const Vec3& v : m.vertices)
      reach = std::max(reach, (v - m.motion.center).norm());
    u = std::max(u, m.motion.max_speed(m.motion.rotates() ? reach : 0.0));
  }
  return u;
}
} // namespace

double reachable_speed(const Scene& scene, const FallBound& fall, const ParticleSpec& ps) {
  const double falling =
      falling_speed(scene, fall, ps) + belt_speed(scene) + 3.0 * wall_speed(scene);
  if (!scene.gas)
    return falling;
  return std::max(falling, scene.gas->velocity.norm() + free_slip_speed(scene, ps));
}

double max_slip_speed(const Scene& scene, const FallBound& fall, const ParticleSpec& ps) {
  if (!scene.gas)
    return 0.0;
  const double free = free_slip_speed(scene, ps);
  if (!scene_has_contacts(scene))
    return free;
  return std::max(free, reachable_speed(scene, fall, ps) + scene.gas->velocity.norm());
}

double reachable_speed(const Scene& scene, const ParticleSpec& ps) {
  return reachable_speed(scene, FallBound(scene), ps);
}

std::vector<LimitingContact> limiting_contacts(const Scene& scene) {
  std::vector<LimitingContact> out;
  if (scene.particles.empty())
    return out;
  const Particles p = make_particles(scene);
  const bool walls = !scene.walls.empty() || !scene.cylinders.empty() || !scene.meshes.empty(),
             pairs = scene_has_pair_contacts(scene);
  const FallBound fall(scene);
  double fastest = 0.0; // any two particles can meet at the sum of their speeds
  std::vector<std::size_t> lightest(scene.materials.size(), p.size()); // by material
  for (std::size_t i = 0; i < p.size(); ++i) {
    const double speed = reachable_speed(scene, fall, scene.particles[i]);
    fastest = std::max(fastest, speed);
    if (walls)
      out.push_back({{p.mass[i], p.radius[i], p.material[i], 0}, speed, true, true});
    std::size_t& l = lightest[static_cast<std::size_t>(p.material[i])];
    if (l == p.size() || p.mass[i] < p.mass[l])
      l = i;
  }
  for (std::size_t a = 0; a < lightest.size(); ++a)
    for (std::size_t b = a; b < lightest.size(); ++b) {
      const std::size_t i = lightest[a], j = lightest[b];
      if (i == p.size() || j == p.size())
        continue; // a material no particle has
      const double m = p.reduced_mass(i, j);
      const double r = p.radius[i] * p.radius[j] / (p.radius[i] + p.radius[j]);
      out.push_back({{m, r, p.material[i], p.material[j]}, 2.0 * fastest, false, pairs});
    }
  return out;
}

CollisionTimes collision_times(const Scene& scene) {
  const double inf = std::numeric_limits<double>::infinity();
  CollisionTimes t{inf, inf, inf, inf};
  const std::vector<LimitingContact> contacts = limiting_contacts(scene);
  with_contact_models(scene, [&](const auto& models) {
    for (const LimitingContact& c : contacts) {
      const auto& model = c.wall ? models.wall : models.pair;
      if (c.possible) {
        double& natural = c.wall ? t.particle_wall_natural : t.particle_particle_natural;
        natural = std::min(natural, model.collision_time(c.pair, c.impact_speed));
      }
      // MFIX's TCOLL: the damped duration of the lightest particles' linear contacts.
      using Law = std::decay_t<decltype(law_for(model.normal, c.pair))>;
      if constexpr (std::is_same_v<Law, LinearSpringDashpot>) {
        const LinearSpringDashpot& law = law_for(model.normal, c.pair);
        double& damped = c.wall ? t.particle_wall : t.particle_particle;
        damped = std::min(damped, collision_time(law.k_n, law.eta(c.pair.m_eff), c.pair.m_eff));
      }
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

#pragma once
// What several test files share: a path for a temporary file, the scenes more than one file
// runs, the fused pass run beside the staged loops (a .vtp read back with VTK:
// test_vtk_helpers.hpp).
#include "io/scene_yaml.hpp"
#include "simulation/simulation.hpp"
#include "walls/plane.hpp"

#include <gtest/gtest.h>

#include <filesystem>
#include <optional>
#include <random>
#include <string>
#include <vector>

namespace vdem::test {

// The first particle's state after every step of the scene `text` (`name` in messages), and the
// energy balance at the end where the scene keeps one.
struct FirstParticleSample {
  Vec3 x, v, w;
};
struct FirstParticleTrace {
  std::vector<FirstParticleSample> steps;
  std::optional<EnergyBalance> energy;
};
inline FirstParticleTrace trace_first_particle(const std::string& text, const std::string& name) {
  const Scene scene = parse_scene(text, name);
  Simulation sim = compose(scene);
  FirstParticleTrace out;
  std::visit(
      [&](auto& e) {
        e.run(scene.end_time, [&](const auto& en) {
          const Particles& p = en.particles();
          out.steps.push_back({p.position[0], p.velocity[0],
                               p.rotates() ? Vec3(p.angular_velocity[0]) : Vec3(Vec3::Zero())});
          return true;
        });
        out.energy = e.energy();
      },
      sim);
  return out;
}

// The particles' positions at the end of the scene `text` (`name` in messages), run to its
// end_time.
inline std::vector<Vec3> final_positions(const std::string& text, const std::string& name) {
  const Scene scene = parse_scene(text, name);
  Simulation sim = compose(scene);
  std::vector<Vec3> out;
  std::visit(
      [&](auto& e) {
        e.run(scene.end_time);
        out.assign(e.particles().position.begin(), e.particles().position.end());
      },
      sim);
  return out;
}

// `name` in the folder `folder` of the system's temporary directory (created if need be).
inline std::string temp_path(const std::string& folder, const std::string& name) {
  const std::filesystem::path dir = std::filesystem::temp_directory_path() / folder;
  std::filesystem::create_directories(dir);
  return (dir / name).string();
}

// DEM02's particle: one sphere (r = 0.1 m, rho = 2600 kg/m^3) released at rest at the centre of
// the unit box of walls under gravity, e_n = 0.9, velocity Verlet at dt = 1e-5 s for 1 s; k_n
// (N/m) as written in the YAML, e.g. "5.0e5".
inline std::string ball_in_box_yaml(const std::string& k_n) {
  return "gravity: [0, 0, -9.81]\n"
         "materials: [{name: m, density: 2600}]\n"
         "contact: {k_n: " +
         k_n +
         ", e_n: 0.9}\n"
         "walls: [{box: {min: [0, 0, 0], max: [1, 1, 1]}}]\n"
         "particles: [{position: [0.5, 0.5, 0.5], radius: 0.1, material: m}]\n"
         "integrator: velocity_verlet\n"
         "time_step: {value: 1.0e-5}\n"
         "end_time: 1.0\n";
}

// Three spheres in a 3 x 3 x 1 m box under gravity, each in its own lane 1 m wide (|v_y| <= 0.3
// m/s), so they never meet each other but hit the floor and the walls; velocity Verlet at a
// step given as a value (a fraction would also count the pair contacts) for 1 s. `extra`: more
// top-level keys (a gas).
inline std::string three_lanes_yaml(const std::string& extra = "") {
  return R"(gravity: [0, 0, -9.81]
materials: [{name: m, density: 2600}]
contact: {k_n: 5.0e5, e_n: 0.8}
walls: [{box: {min: [0, 0, 0], max: [3, 3, 1]}}]
particles:
  - {position: [0.5, 0.5, 0.5], velocity: [-2.0, -0.3, 0], radius: 0.1, material: m}
  - {position: [1.5, 1.5, 0.3], velocity: [1.5, 0.0, 1.0], radius: 0.12, material: m}
  - {position: [2.5, 2.5, 0.7], velocity: [2.5, 0.2, -1.0], radius: 0.08, material: m}
)" + extra +
         R"(integrator: velocity_verlet
time_step: {value: 1.0e-4}
end_time: 1.0
)";
}

// 144 spheres of two sizes (r = 0.9 and 1.2 mm, glass of 2500 kg/m^3) on a 6 x 6 x 4 lattice
// of 3 mm with a random jitter, thrown at up to 0.1 m/s per component into a box of 20 x 20 x
// 40 mm under gravity: they land, bounce, slide, roll and settle, with many contacts starting
// and ending. LSD k_n = 1e5 N/m with restitution e_n, clamped at the end of a contact.
// `frictional`: linear friction (k_t = 2/7 k_n, mu = 0.5, tangential dashpot 0.5 of the normal
// one) and random spins of up to 50 rad/s per component; else frictionless without spin.
// Velocity Verlet at dt to end_time, a Verlet list (skin 0.3 mm), one thread.
inline Scene thrown_bed(bool frictional, double e_n, double dt, double end_time) {
  Scene s;
  s.source = "test";
  s.gravity = Vec3(0, 0, -9.81);
  s.materials = {{"glass", 2500.0, 7.0e10, 0.25, std::nullopt, std::nullopt}};
  const auto box = make_box(Vec3::Zero(), Vec3(0.02, 0.02, 0.04));
  s.walls.assign(box.begin(), box.end());
  s.contact.k_n = 1e5;
  s.contact.e_n = e_n;
  s.contact.end_of_contact = EndOfContact::Clamp;
  if (frictional) {
    s.contact.tangential.law = TangentialLaw::Linear;
    s.contact.tangential.k_t_ratio = 2.0 / 7.0;
    s.contact.tangential.friction = 0.5;
    s.contact.tangential.damping = 0.5;
  }
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  for (int i = 0; i < 6; ++i)
    for (int j = 0; j < 6; ++j)
      for (int k = 0; k < 4; ++k) {
        const double r = (i + j + k) % 2 ? 1.2e-3 : 0.9e-3;
        ParticleSpec p{
            Vec3(2e-3 + 3e-3 * i + 2e-4 * u(rng), 2e-3 + 3e-3 * j + 2e-4 * u(rng), 2e-3 + 3e-3 * k),
            0.2 * Vec3(u(rng) - 0.5, u(rng) - 0.5, u(rng) - 0.5), r, 0};
        if (frictional)
          p.angular_velocity = 100.0 * Vec3(u(rng) - 0.5, u(rng) - 0.5, u(rng) - 0.5);
        s.particles.push_back(p);
      }
  s.neighbor_search.method = NeighborMethod::VerletList;
  s.neighbor_search.skin = 3e-4;
  s.integrator = IntegratorKind::VelocityVerlet;
  s.time_step.value = dt;
  s.end_time = end_time;
  s.threads = 1;
  return s;
}

// A scene without pair contacts run to t_end with integrator k twice: without a neighbour
// search (the engine's fused pass, particle by particle) and with a Verlet list (the staged
// loops). The end states, in that order, and the wall contacts counted over the steps of both.
struct FusedAndStaged {
  std::vector<Particles> end;
  long wall_contacts = 0;
};

inline FusedAndStaged run_fused_and_staged(const Scene& scene, IntegratorKind k, double t_end) {
  FusedAndStaged out;
  for (NeighborMethod m : {NeighborMethod::None, NeighborMethod::VerletList}) {
    Scene s = scene;
    s.integrator = k;
    s.neighbor_search.method = m;
    Simulation sim = compose(s);
    std::visit(
        [&](auto& e) {
          EXPECT_EQ(e.forces().per_particle(), m == NeighborMethod::None);
          e.run(t_end, [&](const auto& en) {
            for (int c : en.particles().contacts)
              out.wall_contacts += c;
            return true;
          });
          out.end.push_back(e.particles());
        },
        sim);
  }
  return out;
}

} // namespace vdem::test

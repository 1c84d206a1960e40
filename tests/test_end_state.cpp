// The end state of a run as a particle file (outputs.end_state, io/end_state.hpp). What must
// hold:
//  - a scene that reads the file back has exactly the particles the run ended with: every
//    position, velocity, spin, radius and mass to the bit, the material and whether fixed;
//    with periodic axes, the positions inside the box; without those that left through an
//    outlet;
//  - a frictionless run started from it goes on as the run that never stopped, to the bit,
//    where the integrator's state is the particles' (symplectic Euler);
//  - what cannot be written or read back is refused, naming the key.
#include "io/end_state.hpp"
#include "io/scene_outputs.hpp"
#include "io/scene_yaml.hpp"
#include "scene/properties.hpp"
#include "simulation/simulation.hpp"
#include "test_helpers.hpp"

#include <fmt/format.h>
#include <gtest/gtest.h>

#include <bit>
#include <cstdint>
#include <filesystem>
#include <fstream>
#include <random>
#include <sstream>
#include <string>

using namespace vdem;

namespace {

std::string read_text(const std::string& path) {
  std::ifstream in(path);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

// Unequal spheres of two materials thrown about between a floor and a lid, periodic along x
// (they drift across its faces), walls at y = 0 and 0.01; one fixed sphere on the floor.
// friction: a tangential law, so that the particles spin.
// periodic false: a wall at x = 0 and 0.01 instead; search: the neighbour search.
std::string bed(const std::string& integrator, bool friction, bool periodic = true,
                const std::string& search = "verlet_list", int n = 24) {
  std::mt19937 rng(5);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  std::vector<std::pair<Vec3, double>> placed = {{Vec3(5e-3, 5e-3, 0.5e-3), 0.5e-3}};
  std::string ps = "  - {position: [5.0e-3, 5.0e-3, 0.6e-3], radius: 0.5e-3, material: steel, "
                   "fixed: true}\n";
  while (static_cast<int>(placed.size()) < n) {
    const double r = 0.3e-3 + 0.4e-3 * u(rng);
    const Vec3 x(1e-3 + 8e-3 * u(rng), 1e-3 + 8e-3 * u(rng), 1.5e-3 + 7e-3 * u(rng));
    bool ok = true;
    for (const auto& [y, s] : placed)
      ok = ok && (x - y).norm() > 1.05 * (r + s);
    if (!ok)
      continue;
    placed.emplace_back(x, r);
    ps += fmt::format("  - {{position: [{:.17g}, {:.17g}, {:.17g}], velocity: [{:.17g}, {:.17g}, "
                      "{:.17g}], radius: {:.17g}, material: {}}}\n",
                      x.x(), x.y(), x.z(), 0.6 + 0.3 * (u(rng) - 0.5), 0.3 * (u(rng) - 0.5),
                      0.3 * (u(rng) - 0.5), r, placed.size() % 2 ? "glass" : "steel");
  }
  return fmt::format(R"(gravity: [0, 0, -9.81]
materials: [{{name: glass, density: 2500}}, {{name: steel, density: 7800}}]
contact: {{k_n: 200, e_n: 0.7{}}}
walls:
  - plane: {{point: [0, 0, 0], normal: [0, 0, 1]}}
  - plane: {{point: [0, 0, 0.01], normal: [0, 0, -1]}}
  - plane: {{point: [0, 0, 0], normal: [0, 1, 0]}}
  - plane: {{point: [0, 0.01, 0], normal: [0, -1, 0]}}
{}
neighbor_search: {{method: {}}}
particles:
{}integrator: {}
time_step: {{fraction_of_collision_time: 0.02}}
end_time: 0.05
)",
                     friction ? ", tangential: {law: linear, k_t_ratio: 0.4, damping: 0.1, "
                                "friction: 0.3}"
                              : "",
                     periodic ? "periodic: {x: [0, 0.01]}"
                              : "  - plane: {point: [0, 0, 0], normal: [1, 0, 0]}\n"
                                "  - plane: {point: [0.01, 0, 0], normal: [-1, 0, 0]}",
                     search, ps, integrator);
}

// Runs `scene` to its end and writes the end state to `path` as `vdem run` does.
Particles run_and_write(const Scene& scene, const std::string& path) {
  Scene s = scene;
  s.outputs.end_state = EndStateOutput{path};
  Particles end;
  Simulation sim = compose(s);
  std::visit(
      [&](auto& e) {
        e.run(s.end_time);
        SceneOutputs outputs(s, e.dt(), std::nullopt);
        outputs.write_end_state(e.steps(), e.time(), e.particles());
        outputs.finish();
        end = e.particles();
      },
      sim);
  return end;
}

// The scene that reads the end state at `path`: `base`'s particles replaced by the line the
// file's header gives for it.
std::string reading(const std::string& base, const std::string& path) {
  const std::string text = read_text(path);
  const std::string mark = "# read it with  ";
  const std::size_t at = text.find(mark);
  EXPECT_NE(at, std::string::npos) << text.substr(0, 300);
  std::string line = text.substr(at + mark.size(), text.find('\n', at) - at - mark.size());
  // The header names the file alone; the scene is written beside it.
  const std::size_t p = base.find("particles:\n"), q = base.find("integrator:");
  return base.substr(0, p) + line + "\nallow_initial_overlap: true\n" + base.substr(q);
}

// The particles a scene starts with, as its engine holds them (spins set where they rotate).
Particles initial_particles(const Scene& s) {
  Particles p;
  Simulation sim = compose(s);
  std::visit([&](auto& e) { p = e.particles(); }, sim);
  return p;
}

void expect_same_particles(const Particles& a, const Particles& b) {
  ASSERT_EQ(a.size(), b.size());
  for (std::size_t i = 0; i < a.size(); ++i) {
    EXPECT_EQ(a.position[i], b.position[i]) << i;
    EXPECT_EQ(a.velocity[i], b.velocity[i]) << i;
    EXPECT_EQ(a.radius[i], b.radius[i]) << i;
    EXPECT_EQ(a.mass[i], b.mass[i]) << i;
    EXPECT_EQ(a.material[i], b.material[i]) << i;
    EXPECT_EQ(a.fixed(i), b.fixed(i)) << i;
    ASSERT_EQ(a.rotates(), b.rotates());
    if (a.rotates()) {
      EXPECT_EQ(a.angular_velocity[i], b.angular_velocity[i]) << i;
    }
  }
}

class EndStateRoundTrip : public ::testing::TestWithParam<bool> {};

// Read back, the file gives the particles the run ended with, to the bit: wrapped into the
// periodic box, the fixed sphere fixed, each of its material, spinning where friction spins them.
TEST_P(EndStateRoundTrip, AReadBackSceneHasTheParticlesTheRunEndedWith) {
  const bool friction = GetParam();
  const std::string dir = test::temp_path("vdem_end_state", "");
  const std::string path = dir + (friction ? "bed_friction.txt" : "bed.txt");
  const std::string text = bed("velocity_verlet", friction);
  const Scene scene = parse_scene(text, dir + "bed.yaml");
  Particles end = run_and_write(scene, path);
  // The run moved them across the periodic faces; since the last list rebuild some may stand
  // outside the box, and the file has them wrapped.
  scene.periodic.wrap_all(end);
  std::size_t crossed = 0;
  for (std::size_t i = 0; i < end.size(); ++i) {
    EXPECT_GE(end.position[i].x(), 0.0);
    EXPECT_LT(end.position[i].x(), 0.01);
    crossed += end.image[i][0] != 0;
  }
  EXPECT_GT(crossed, 5u);
  const std::string header = read_text(path).substr(0, 400);
  EXPECT_NE(header.find(friction ? "columns: [x, y, z, r, vx, vy, vz, wx, wy, wz, material, fixed]"
                                 : "columns: [x, y, z, r, vx, vy, vz, material, fixed]"),
            std::string::npos)
      << header;
  const Scene again = parse_scene(reading(text, path), dir + "again.yaml");
  EXPECT_EQ(std::filesystem::path(again.particles_file), std::filesystem::path(path));
  // The file itself has them inside the box (the reader would wrap them too; LAMMPS would not).
  for (const ParticleSpec& q : again.particles) {
    EXPECT_GE(q.position.x(), 0.0);
    EXPECT_LT(q.position.x(), 0.01);
  }
  const Particles read = initial_particles(again);
  expect_same_particles(read, end);
  EXPECT_TRUE(read.fixed(0));
  if (friction) {
    double spin = 0.0;
    for (const Vec3& w : end.angular_velocity)
      spin = std::max(spin, w.norm());
    EXPECT_GT(spin, 1.0); // rad/s: the columns carried something
  }
}

INSTANTIATE_TEST_SUITE_P(FrictionlessAndWithFriction, EndStateRoundTrip, ::testing::Bool(),
                         [](const auto& info) { return info.param ? "Friction" : "Frictionless"; });

// Frictionless, the state of symplectic Euler is the particles' (positions, velocities, and the
// accelerations they give, evaluated at both): a run started from the end state ends where the
// run that went on to the sum of both end times ends, to the bit; the Verlet list built at the
// restart sums each particle's pairs in the same (index) order. Not so for velocity Verlet,
// whose last evaluation saw the half-kicked velocity (its dashpots' forces differ from those at
// the written one), Adams-Bashforth (past rates) or friction (springs): the file does not hold
// what a checkpoint does.
TEST(EndState, ARunStartedFromItGoesOnAsTheRunThatNeverStopped) {
  const std::string dir = test::temp_path("vdem_end_state", "");
  for (const std::string integrator : {"symplectic_euler"}) {
    // No periodic axes: a wrap at another step would move a position by a rounded box length.
    const std::string text = bed(integrator, false, false);
    Scene first = parse_scene(text, dir + "first.yaml");
    const double dt = resolve_time_step(first);
    first.end_time = 1500 * dt;
    const std::string path = dir + "half_" + integrator + ".txt";
    run_and_write(first, path);
    Scene second = parse_scene(reading(text, path), dir + "second.yaml");
    second.end_time = 1500 * dt;
    Scene whole = parse_scene(text, dir + "whole.yaml");
    whole.end_time = 3000 * dt;
    const auto end_of = [](const Scene& s) {
      Particles p;
      long steps = 0;
      Simulation sim = compose(s);
      std::visit(
          [&](auto& e) {
            e.run(s.end_time);
            p = e.particles();
            steps = e.steps();
          },
          sim);
      return std::pair(p, steps);
    };
    const auto [a, na] = end_of(second);
    const auto [b, nb] = end_of(whole);
    EXPECT_EQ(na, 1500);
    EXPECT_EQ(nb, 3000);
    SCOPED_TRACE(integrator);
    // The same particles in the same slots (ids differ: the read-back scene numbers from 0, as
    // does this one).
    ASSERT_EQ(a.size(), b.size());
    for (std::size_t i = 0; i < a.size(); ++i) {
      ASSERT_EQ(a.position[i], b.position[i]) << integrator << " particle " << i;
      ASSERT_EQ(a.velocity[i], b.velocity[i]) << integrator << " particle " << i;
    }
  }
}

// The particles that left through an outlet are not in it; those left are, in their order.
TEST(EndState, WhatLeftThroughAnOutletIsNotInIt) {
  const std::string dir = test::temp_path("vdem_end_state", "");
  const std::string text = R"(gravity: [0, 0, -9.81]
materials: [{name: m, density: 2500}]
contact: {k_n: 1.0e4, e_n: 0.5}
walls: [{plane: {point: [0, 0, 0], normal: [0, 0, 1], opening: 0.02}}]
outlets: [{name: below, region: {half_space: {point: [0, 0, -0.05], normal: [0, 0, -1]}}}]
particles:
  - {position: [0, 0, 0.02], radius: 0.005, material: m}
  - {position: [0.1, 0, 0.02], radius: 0.005, material: m}
  - {position: [0.005, 0.005, 0.05], radius: 0.004, material: m}
  - {position: [-0.1, 0, 0.02], radius: 0.006, material: m}
integrator: velocity_verlet
time_step: {value: 1.0e-5}
end_time: 0.4
)";
  const std::string path = dir + "after_outlet.txt";
  const Particles end = run_and_write(parse_scene(text, dir + "outlet.yaml"), path);
  ASSERT_EQ(end.size(), 2u); // the two through the opening left
  const Scene again = parse_scene(
      "gravity: [0, 0, -9.81]\nmaterials: [{name: m, density: 2500}]\ncontact: {k_n: 1.0e4, "
      "e_n: 0.5}\nparticles: {file: after_outlet.txt, columns: [x, y, z, r, vx, vy, vz, "
      "material, fixed]}\nallow_initial_overlap: true\nintegrator: velocity_verlet\nend_time: "
      "0.1\ntime_step: {value: "
      "1.0e-5}\n",
      dir + "after.yaml");
  const Particles read = initial_particles(again);
  expect_same_particles(read, end);
  EXPECT_EQ(read.radius[0], 0.005);
  EXPECT_EQ(read.radius[1], 0.006);
}

// Numbers at the edges of the doubles read back to the bit, their signs too: -0, the smallest
// subnormal, the largest double, 0.1 + 0.2 (17 significant digits), 1e16 (where fixed and
// exponent notation meet).
TEST(EndState, EveryDoubleReadsBackToTheBitSignIncluded) {
  const std::string dir = test::temp_path("vdem_end_state", "");
  Scene s;
  s.source = dir + "edges.yaml";
  s.materials.push_back(Material{});
  s.materials[0].name = "m";
  s.materials[0].density = 2500.0;
  s.outputs.end_state = EndStateOutput{dir + "edges.txt"};
  const std::vector<double> edges = {-0.0,      5e-324, -2.5e-310, 1.7976931348623157e308,
                                     0.1 + 0.2, 1e16,   -1e-300,   123456789.123456789};
  // Positions of a size the start checks take (their cell grid spans the particles).
  const std::vector<double> small = {-0.0, 5e-324, -2.5e-310, 0.1 + 0.2};
  Particles p;
  for (std::size_t k = 0; k + 2 < edges.size(); ++k)
    p.add(Vec3(0.1 * static_cast<double>(k), small[k % 4], small[(k + 1) % 4]),
          Vec3(edges[k + 2], edges[k], edges[k + 1]), 1e-3, 2500.0, 0, static_cast<int>(k));
  {
    SceneOutputs outputs(s, 1e-5, std::nullopt);
    outputs.write_end_state(7, 7e-5, p);
  }
  const Scene back = parse_scene(
      "materials: [{name: m, density: 2500}]\n"
      "contact: {k_n: 1.0e4, e_n: 0.5}\n"
      "particles: {file: edges.txt, columns: [x, y, z, r, vx, vy, vz, material, fixed]}\n"
      "integrator: velocity_verlet\ntime_step: {value: 1.0e-5}\nend_time: 1.0e-4\n"
      "stability_check: off\nallow_initial_overlap: true\n",
      dir + "edges_back.yaml");
  ASSERT_EQ(back.particles.size(), p.size());
  const auto bits = [](double x) { return std::bit_cast<std::uint64_t>(x); };
  for (std::size_t i = 0; i < p.size(); ++i)
    for (int a = 0; a < 3; ++a) {
      EXPECT_EQ(bits(back.particles[i].position[a]), bits(p.position[i][a])) << i << " " << a;
      EXPECT_EQ(bits(back.particles[i].velocity[a]), bits(p.velocity[i][a])) << i << " " << a;
    }
}

// An end state of an earlier run under the name is removed when the outputs open (a run that
// then stops on an instability leaves none, not a stale one), and an unfilled one leaves
// nothing; a file there that is not an end state, or a folder, is refused, never removed. With
// no particle left the file says that no scene can start from it.
TEST(EndState, AStaleOneIsRemovedAndNothingElseIs) {
  const std::string dir = test::temp_path("vdem_end_state", "");
  const std::string path = dir + "stale.txt";
  std::filesystem::remove_all(path);
  const Scene s = parse_scene("gravity: [0, 0, -9.81]\nmaterials: [{name: m, density: 2500}]\n"
                              "contact: {k_n: 1.0e4, e_n: 0.5}\n"
                              "particles: [{position: [0, 0, 0.02], radius: 0.005, material: m}]\n"
                              "integrator: velocity_verlet\ntime_step: {value: 1.0e-5}\n"
                              "end_time: 0.01\noutputs: {end_state: {file: " +
                                  path + "}}\n",
                              dir + "stale.yaml");
  std::ofstream(path) << kEndStateFirstLine << "an earlier run at t = 1 s (step 9): 1 particle\n";
  {
    SceneOutputs outputs(s, 1e-5, std::nullopt);
    EXPECT_FALSE(std::filesystem::exists(path)); // gone as the outputs open
  } // the run never reached its end: nothing under either name
  EXPECT_FALSE(std::filesystem::exists(path));
  EXPECT_FALSE(std::filesystem::exists(path + ".part"));
  std::ofstream(path) << "gravity: [0, 0, -9.81]  # somebody's scene\n";
  try {
    SceneOutputs outputs(s, 1e-5, std::nullopt);
    ADD_FAILURE() << "a file that is not an end state was replaced";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("outputs.end_state.file: '" + path +
                                         "' is a file that is not an end state"),
              std::string::npos)
        << e.what();
  }
  EXPECT_EQ(read_text(path), "gravity: [0, 0, -9.81]  # somebody's scene\n");
  std::filesystem::remove(path);
  std::filesystem::create_directories(path);
  EXPECT_THROW(SceneOutputs(s, 1e-5, std::nullopt), InputError);
  std::filesystem::remove(path);
  {
    SceneOutputs outputs(s, 1e-5, std::nullopt);
    outputs.write_end_state(3, 3e-5, Particles{});
  }
  const std::string empty = read_text(path);
  EXPECT_NE(empty.find("no particle is left"), std::string::npos) << empty;
  EXPECT_NE(empty.find("): 0 particles\n"), std::string::npos) << empty;
}

// Refused, naming the key: no file, an unknown key, a material name the material column
// cannot hold; the file one the run writes otherwise or reads.
TEST(EndState, WhatCannotBeWrittenOrReadBackIsRefused) {
  const std::string dir = test::temp_path("vdem_end_state", "");
  const std::string base = "gravity: [0, 0, -9.81]\nmaterials: [{name: m, density: 2500}]\n"
                           "contact: {k_n: 1.0e4, e_n: 0.5}\n"
                           "particles: [{position: [0, 0, 0.02], radius: 0.005, material: m}]\n"
                           "integrator: velocity_verlet\ntime_step: {value: 1.0e-5}\n"
                           "end_time: 0.01\n";
  const auto refused = [&](const std::string& text, const std::string& expected) {
    try {
      const Scene s = parse_scene(text, dir + "bad.yaml");
      SceneOutputs outputs(s, 1e-5, std::nullopt);
      ADD_FAILURE() << "accepted: " << text;
    } catch (const InputError& e) {
      EXPECT_NE(std::string(e.what()).find(expected), std::string::npos) << e.what();
    }
  };
  refused(base + "outputs: {end_state: {}}\n", "outputs.end_state.file: missing required key");
  refused(base + "outputs: {end_state: {file: ''}}\n", "outputs.end_state.file: must not be empty");
  refused(base + "outputs: {end_state: {file: a.txt, every_steps: 10}}\n",
          "outputs.end_state.every_steps: unknown key");
  std::string spaced = base;
  spaced.replace(spaced.find("name: m,"), 8, "name: 'a b',");
  spaced.replace(spaced.find("material: m}"), 12, "material: 'a b'}");
  refused(spaced + "outputs: {end_state: {file: a.txt}}\n",
          "outputs.end_state: material 'a b' cannot be a word of the end state's material "
          "column");
  refused(base + "outputs: {trajectory_csv: {file: " + dir + "t.csv, every_steps: 10}, " +
              "end_state: {file: " + dir + "t.csv}}\n",
          "outputs.end_state.file: '" + dir + "t.csv' is the trajectory CSV");
  refused(base + "outputs: {vtk: {folder: " + dir + "series, every_steps: 10}, " +
              "end_state: {file: " + dir + "series/particles.pvd}}\n",
          "outputs.end_state.file: '" + dir + "series/particles.pvd' is a file of the VTK series");
  // Written over its own input, the scene would start from its end the next time.
  {
    std::ofstream(dir + "input.txt") << "0 0 0.02 0.005\n";
    const std::string text = "gravity: [0, 0, -9.81]\nmaterials: [{name: m, density: 2500}]\n"
                             "contact: {k_n: 1.0e4, e_n: 0.5}\n"
                             "particles: {file: input.txt, material: m}\n"
                             "integrator: velocity_verlet\ntime_step: {value: 1.0e-5}\n"
                             "end_time: 0.01\n"
                             "outputs: {end_state: {file: " +
                             dir + "input.txt}}\n";
    refused(text, "is the particle file this scene reads");
  }
  // A checkpoint under the end state's name.
  const Scene s =
      parse_scene(base + "outputs: {end_state: {file: " + dir + "end.txt}}\n", dir + "ok.yaml");
  try {
    SceneOutputs::check_not_an_output(s, std::nullopt, dir + "end.txt", "checkpoint.file");
    ADD_FAILURE() << "a checkpoint over the end state was accepted";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("checkpoint.file: '" + dir + "end.txt' is the end state"),
              std::string::npos)
        << e.what();
  }
}

} // namespace

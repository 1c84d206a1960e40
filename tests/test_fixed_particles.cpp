// Fixed particles (`fixed: true`: a rough wall made of spheres). A fixed particle is a body of
// infinite mass held at rest: a sphere bouncing on top of one bounces as on a plane wall with
// the same law; fixed particles never move, whatever hits them, and the energy balance of a
// sphere settling in a pocket of fixed spheres closes; the scene keys refuse a moving one.
#include "io/scene_yaml.hpp"
#include "simulation/simulation.hpp"

#include <fmt/format.h>
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

using namespace vdem;

namespace {

struct Sample {
  Vec3 x, v;
};

std::vector<std::vector<Sample>> run_all(const Scene& scene) {
  Simulation sim = compose(scene);
  std::vector<std::vector<Sample>> out;
  std::visit(
      [&](auto& e) {
        e.run(scene.end_time, [&](const auto& en) {
          std::vector<Sample> row;
          for (std::size_t i = 0; i < en.particles().size(); ++i)
            row.push_back({en.particles().position[i], en.particles().velocity[i]});
          out.push_back(row);
          return true;
        });
      },
      sim);
  return out;
}

constexpr const char* kBounce = R"(gravity: [0, 0, -9.81]
materials: [{{name: glass, density: 2500}}]
contact: {{k_n: 1.0e5, e_n: 0.7}}
{}
integrator: {}
time_step: {{value: 2.0e-6}}
end_time: 0.6
)";

} // namespace

class FixedSphere : public ::testing::TestWithParam<std::string> {};

// A sphere (r = 5 mm) dropped from z = 5 cm onto the plane z = 0, and the same sphere dropped
// onto the top of a fixed sphere of radius 1 cm centred at z = -1 cm: the pair's normal is +z
// to the bit, its effective mass is the free sphere's, its overlap r + R - |d| is the plane's
// r - z up to the rounding of z + R, and the linear law is the same: every step's height and
// velocity agree to that rounding through the bounces and the rest that follows (measured
// 1.2e-15 to 5.1e-15 m and 1.3e-11 to 3.9e-11 m/s; limits 1e-13 m and 1e-10 m/s), and the fixed
// sphere does not move.
TEST_P(FixedSphere, ASphereBouncesOnAFixedOneAsOnAPlane) {
  const std::string integrator = GetParam();
  const std::string falling = "{position: [0, 0, 0.05], radius: 0.005, material: glass}";
  const Scene plane = parse_scene(
      fmt::format(kBounce,
                  "walls: [{plane: {point: [0, 0, 0], normal: [0, 0, 1]}}]\nparticles: [" +
                      falling + "]",
                  integrator),
      "plane.yaml");
  const Scene fixed = parse_scene(
      fmt::format(kBounce,
                  "particles: [" + falling +
                      ", {position: [0, 0, -0.01], radius: 0.01, material: glass, fixed: true}]",
                  integrator),
      "fixed.yaml");
  const auto a = run_all(plane), b = run_all(fixed);
  ASSERT_EQ(a.size(), b.size());
  double dz = 0, dv = 0;
  int bounces = 0;
  for (std::size_t k = 0; k < a.size(); ++k) {
    dz = std::max(dz, (a[k][0].x - b[k][0].x).norm());
    dv = std::max(dv, (a[k][0].v - b[k][0].v).norm());
    ASSERT_EQ(b[k][1].x, Vec3(0, 0, -0.01)) << "step " << k;
    ASSERT_EQ(b[k][1].v, Vec3::Zero()) << "step " << k;
    if (k > 0 && a[k - 1][0].v.z() < 0 && a[k][0].v.z() >= 0)
      ++bounces;
  }
  std::printf(
      "%s: %d reversals of v_z; max |x_fixed - x_plane| %.3g m, |v_fixed - v_plane| %.3g m/s\n",
      integrator.c_str(), bounces, dz, dv);
  EXPECT_GE(bounces, 3);
  // MFIX's Adams-Bashforth carries the difference further once the sphere rests on its contact
  // (its two-step recursion grows a rounding-level mode there): measured 1.8e-13 m, 1.3e-9 m/s.
  const bool ab2 = integrator == "adams_bashforth_mfix";
  EXPECT_LT(dz, ab2 ? 1e-12 : 1e-13);
  EXPECT_LT(dv, ab2 ? 1e-8 : 1e-10);
}

INSTANTIATE_TEST_SUITE_P(EveryIntegrator, FixedSphere,
                         ::testing::Values("symplectic_euler", "velocity_verlet",
                                           "adams_bashforth_mfix", "event_rk4"));

// A sphere set down into the pocket of three fixed spheres that rest on a floor (fixed particles
// touching a wall, and each other), with friction and rotation: the fixed ones keep their
// positions, zero velocities and zero spins to the bit, while their contacts push the free one,
// which comes to rest in the pocket at the height its geometry gives (centres at R + r from
// each fixed centre, less the overlaps, below 1e-6 m here); the energy balance closes.
TEST(FixedParticles, NeverMoveAndHoldASphereInTheirPocket) {
  const double R = 0.01, r = 0.008;
  const double a = 2.0 * R / std::sqrt(3.0); // the fixed centres' distance from the axis
  // At rest in the pocket: the centre on the axis at R + sqrt((R + r)^2 - a^2); set down 1 mm
  // above it, a little off the axis.
  const double z_rest = R + std::sqrt((R + r) * (R + r) - a * a);
  std::string fixed;
  for (int k = 0; k < 3; ++k) {
    const double phi = 2.0 * M_PI * k / 3.0;
    fixed += fmt::format(", {{position: [{:.17g}, {:.17g}, {}], radius: {}, material: glass, "
                         "fixed: true}}",
                         a * std::cos(phi), a * std::sin(phi), R, R);
  }
  const Scene s = parse_scene(fmt::format(R"(gravity: [0, 0, -9.81]
materials: [{{name: glass, density: 2500}}]
contact: {{k_n: 1.0e5, e_n: 0.3, tangential: {{law: linear, k_t_ratio: 0.8, damping: 0.5,
           friction: 0.4}}}}
walls: [{{plane: {{point: [0, 0, 0], normal: [0, 0, 1]}}}}]
particles: [{{position: [0.0002, 0.0001, {:.17g}], radius: {}, material: glass}}{}]
integrator: velocity_verlet
time_step: {{value: 2.0e-6}}
end_time: 0.6
energy: true
allow_initial_overlap: true
)",
                                          z_rest + 0.001, r, fixed),
                              "pocket.yaml");
  Simulation sim = compose(s);
  std::visit(
      [&](auto& e) {
        e.run(s.end_time);
        const Particles& p = e.particles();
        for (std::size_t i = 1; i < 4; ++i) {
          EXPECT_EQ(p.position[i], s.particles[i].position);
          EXPECT_EQ(p.velocity[i], Vec3::Zero());
          EXPECT_EQ(p.angular_velocity[i], Vec3::Zero());
        }
        const double z = z_rest;
        const Vec3 x = p.position[0];
        std::printf("pocket: free sphere at (%.3g, %.3g, %.9f) m (geometry %.9f), speed %.3g m/s\n",
                    x.x(), x.y(), x.z(), z, p.velocity[0].norm());
        EXPECT_LT(p.velocity[0].norm(), 1e-4);
        EXPECT_NEAR(x.z(), z, 1e-6);
        EXPECT_NEAR(std::hypot(x.x(), x.y()), 0.0, 1e-6);
        const auto b = e.energy();
        ASSERT_TRUE(b);
        std::printf("pocket: balance error %.3g J of %.3g J initial, %.3g J dissipated\n",
                    b->error(), b->initial, b->dissipated());
        EXPECT_LT(std::abs(b->error()), 1e-2 * b->dissipated());
      },
      sim);
}

TEST(FixedParticles, TheSceneKeysRefuseAMovingFixedParticle) {
  const auto error = [](const std::string& particles) -> std::string {
    try {
      parse_scene(fmt::format(kBounce, "particles: [" + particles + "]", "velocity_verlet"),
                  "bad.yaml");
    } catch (const InputError& e) {
      return e.what();
    }
    return "no error";
  };
  EXPECT_NE(error("{position: [0, 0, 0], radius: 0.01, material: glass, fixed: true, "
                  "velocity: [1, 0, 0]}")
                .find("particles[0].fixed: a fixed particle is held at rest"),
            std::string::npos);
  EXPECT_NE(error("{position: [0, 0, 0], radius: 0.01, material: glass, fixed: yes}")
                .find("particles[0].fixed: must be true or false"),
            std::string::npos);
}

// Two fixed spheres that overlap (a rough wall built of interpenetrating spheres) form no contact:
// neither can move, so the scene starts without allow_initial_overlap, no search lists the pair,
// and a free sphere dropped onto them feels both, with an effective mass of its own mass.
TEST(FixedParticles, OverlappingFixedSpheresFormNoContact) {
  for (const char* search : {"all_pairs", "cell_list", "verlet_list"}) {
    const Scene s = parse_scene(
        fmt::format(kBounce,
                    "particles: [{position: [-0.006, 0, 0], radius: 0.01, material: glass, fixed: "
                    "true}, {position: [0.006, 0, 0], radius: 0.01, material: glass, fixed: "
                    "true}, {position: [0, 0, 0.03], radius: 0.005, material: glass}]\n"
                    "neighbor_search: {method: " +
                        std::string(search) + "}",
                    "velocity_verlet"),
        "overlap.yaml");
    Simulation sim = compose(s);
    std::visit(
        [&](auto& e) {
          const HalfList& list = e.forces().search()->pairs();
          EXPECT_EQ(list.offsets[1] - list.offsets[0], 0u) << search << ": fixed pair listed";
          double lowest = 1.0;
          e.run(0.2, [&](const auto& en) {
            lowest = std::min(lowest, en.particles().position[2].z());
            return true;
          });
          // The free sphere bounces off the pair's saddle, x = 0: its top contact height is
          // sqrt((0.015)^2 - 0.006^2) = 13.7 mm, less a small overlap.
          const double rest = std::sqrt(0.015 * 0.015 - 0.006 * 0.006);
          EXPECT_GT(lowest, rest - 2e-4) << search;
          EXPECT_LT(lowest, rest) << search;
          EXPECT_EQ(e.particles().position[0], s.particles[0].position) << search;
        },
        sim);
  }
}

// The other two ways to give fixed particles: a particle file's `fixed` column (0 or 1) and an
// insert block's `fixed: true` (a rough floor of random spheres).
TEST(FixedParticles, AFileColumnAndAnInsertBlockGiveThemToo) {
  const auto dir = std::filesystem::temp_directory_path() / "vdem_test_fixed_particles";
  std::filesystem::create_directories(dir);
  std::ofstream(dir / "p.txt") << "0 0 0.02 0.005 0\n0 0 0 0.01 1\n";
  std::ofstream(dir / "scene.yaml")
      << fmt::format(kBounce,
                     "particles: {file: p.txt, material: glass, columns: [x, y, z, r, fixed]}\n"
                     "insert:\n  - region: {box: {min: [0.1, 0.1, 0.1], max: [0.2, 0.2, 0.2]}}\n"
                     "    count: 20\n    radius: 0.005\n    material: glass\n    fixed: true",
                     "velocity_verlet");
  const Scene s = load_scene((dir / "scene.yaml").string());
  ASSERT_EQ(s.particles.size(), 22u);
  EXPECT_FALSE(s.particles[0].fixed);
  for (std::size_t i = 1; i < s.particles.size(); ++i)
    EXPECT_TRUE(s.particles[i].fixed) << i;
  std::ofstream(dir / "p.txt") << "0 0 0.02 0.005 2\n";
  try {
    load_scene((dir / "scene.yaml").string());
    FAIL() << "no error";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("p.txt:1: fixed must be 0 or 1, got 2"), std::string::npos)
        << e.what();
  }
  std::filesystem::remove_all(dir);
}

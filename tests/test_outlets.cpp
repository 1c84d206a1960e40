// Outlets (walls/outlet.hpp): after each step a particle whose centre is in an outlet's region
// leaves the run, counted with its mass and logged with the time it left. The particles that
// stay run as they would have with the others still there, as long as those never touch them
// again: the slots, the integrators' histories and the neighbour lists follow them. Their
// energy closes the balance with what the leavers took.
#include "io/scene_yaml.hpp"
#include "simulation/simulation.hpp"

#include <fmt/format.h>
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <map>
#include <numbers>
#include <optional>
#include <string>
#include <tuple>
#include <vector>

using namespace vdem;

namespace {

constexpr double kG = 9.81, kDt = 1.0e-5;

std::string vec(const Vec3& v) {
  return fmt::format("[{:.17g}, {:.17g}, {:.17g}]", v.x(), v.y(), v.z());
}

// Spheres thrown at a wall x = 0 at different heights and speeds, bouncing off it while they fall;
// pairs of them collide in the air too (with a search); the outlet is the half-space below
// z = -0.05 (normal -z), or none.
// With a gas: radii from 2.8 to 4 mm, so that each sphere's drag coefficients differ.
std::string scene_text(const std::string& integrator, const std::string& search, bool outlet,
                       bool energy = false, bool gas = false,
                       const std::string& contact = "{k_n: 1.0e4, e_n: 0.7}") {
  std::string ps;
  for (int k = 0; k < 16; ++k) {
    // Heights 0.0 to 0.15 m, 0.01 m apart; speeds toward the wall; every other one also moves
    // toward its upper neighbour, so that some pairs meet.
    const Vec3 x(0.01 + 0.002 * (k % 4), 0.0, 0.01 * k);
    const Vec3 v(-0.2 - 0.03 * k, 0.0, k % 2 == 0 ? 0.3 : 0.0);
    ps += fmt::format("{}{{position: {}, velocity: {}, radius: {}, material: m}}", k ? ", " : "",
                      vec(x), vec(v), gas ? 0.004 - 0.0004 * (k % 4) : 0.004);
  }
  return fmt::format(R"(gravity: [0, 0, -9.81]
materials: [{{name: m, density: 2500}}]
contact: {}
walls: [{{plane: {{point: [0, 0, 0], normal: [1, 0, 0], name: wall}}}}]
particles: [{}]
integrator: {}
time_step: {{value: {}}}
end_time: 0.3
neighbor_search: {{method: {}}}
energy: {}
{}{})",
                     contact, ps, integrator, kDt, search, energy ? "true" : "false",
                     gas ? "gas: {density: 1.2, viscosity: 1.8e-5, velocity: [0, 0, 2.0], drag: "
                           "schiller_naumann}\n"
                         : "",
                     outlet ? "outlets: [{name: floor, region: {half_space: {point: [0, 0, -0.05], "
                              "normal: [0, 0, -1]}}}]\n"
                            : "");
}

struct Track {
  std::map<int, std::vector<Vec3>> x; // by id: the position after every step it was in the run
  std::vector<OutflowEvent> outflow;
  std::vector<OutletTally> tallies;
  std::optional<EnergyBalance> energy;
};

Track run(const std::string& text) {
  const Scene scene = parse_scene(text, "outlets.yaml");
  Simulation sim = compose(scene);
  Track t;
  std::visit(
      [&](auto& e) {
        e.run(scene.end_time, [&](const auto& en) {
          const Particles& p = en.particles();
          for (std::size_t i = 0; i < p.size(); ++i)
            t.x[p.id[i]].push_back(p.position[i]);
          return true;
        });
        t.outflow = e.outflow();
        t.tallies = e.outlet_tallies();
        t.energy = e.energy();
      },
      sim);
  return t;
}

using Combination = std::tuple<std::string, std::string>; // integrator, search

class Outflow : public ::testing::TestWithParam<Combination> {};

// Every sphere leaves at the first step whose end finds its centre below the outlet's plane,
// once, and until then moves exactly as in the run without the outlet: to the bit where each
// sphere's force has one term at a time (no search: a sphere touches only the wall), and to the
// rounding of force sums taken in another order where pairs meet too (the lists are rebuilt
// after each departure; limit 1e-12 m). Adams-Bashforth's previous rates follow their spheres:
// the wall's impacts make them differ from sphere to sphere, so a history left in the wrong
// slot moves a sphere by far more.
TEST_P(Outflow, EverySphereLeavesOnceAndTheOthersRunAsBefore) {
  const auto& [integrator, search] = GetParam();
  const Track with = run(scene_text(integrator, search, true));
  const Track without = run(scene_text(integrator, search, false));
  ASSERT_EQ(with.tallies.size(), 1u);
  EXPECT_EQ(with.tallies[0].count, 16);
  EXPECT_EQ(with.outflow.size(), 16u);
  const double mass = 2500.0 * 4.0 / 3.0 * std::numbers::pi * std::pow(0.004, 3);
  EXPECT_NEAR(with.tallies[0].mass, 16 * mass, 1e-15 * 16 * mass);
  const bool exact = search == "none";
  double worst = 0.0;
  std::map<int, int> left;
  for (const OutflowEvent& e : with.outflow) {
    ++left[e.id];
    const std::vector<Vec3>& a = with.x.at(e.id);
    const std::vector<Vec3>& b = without.x.at(e.id);
    // It left at the end of the step after the last the observer saw it in, the first that put
    // it below the plane, where the run without the outlet had it too.
    ASSERT_LT(a.size(), b.size());
    EXPECT_NEAR(e.time, static_cast<double>(a.size() + 1) * kDt, 1e-9 * kDt);
    EXPECT_LE(e.position.z(), -0.05) << "sphere " << e.id;
    EXPECT_GT(a.back().z(), -0.05) << "sphere " << e.id;
    worst = std::max(worst, (e.position - b[a.size()]).norm());
    if (exact) {
      EXPECT_EQ(e.position, b[a.size()]) << "sphere " << e.id;
    }
    for (std::size_t k = 0; k < a.size(); ++k) {
      if (exact) {
        ASSERT_EQ(a[k], b[k]) << "sphere " << e.id << ", step " << k;
      }
      worst = std::max(worst, (a[k] - b[k]).norm());
    }
  }
  EXPECT_EQ(left.size(), 16u);
  for (const auto& [id, n] : left)
    EXPECT_EQ(n, 1) << "sphere " << id;
  std::printf("%s %s: 16 left between %.4g s and %.4g s; largest difference from the run "
              "without the outlet %.3g m\n",
              integrator.c_str(), search.c_str(), with.outflow.front().time,
              with.outflow.back().time, worst);
  EXPECT_LT(worst, 1e-12);
}

INSTANTIATE_TEST_SUITE_P(
    EveryIntegratorAndSearch, Outflow,
    ::testing::Combine(::testing::Values("velocity_verlet", "symplectic_euler",
                                         "adams_bashforth_mfix"),
                       ::testing::Values("none", "all_pairs", "cell_list", "verlet_list")),
    [](const auto& info) { return std::get<0>(info.param) + "_" + std::get<1>(info.param); });

// In a gas (an updraft of 2 m/s, below the spheres' terminal speeds), each sphere's drag and
// buoyancy coefficients follow it when others leave: the run is the one without the outlet, to
// the bit without pair contacts.
TEST(Outflow, TheGasCoefficientsFollowTheirSpheres) {
  const Track with = run(scene_text("velocity_verlet", "none", true, false, true));
  const Track without = run(scene_text("velocity_verlet", "none", false, false, true));
  EXPECT_EQ(with.tallies[0].count, 16);
  for (const OutflowEvent& e : with.outflow) {
    const std::vector<Vec3>& a = with.x.at(e.id);
    for (std::size_t k = 0; k < a.size(); ++k)
      ASSERT_EQ(a[k], without.x.at(e.id)[k]) << "sphere " << e.id << ", step " << k;
  }
}

// With friction, each sphere's tangential spring on the wall (and its spin) follows it when
// others leave, for event_rk4 too (whose steps begin by freezing the contacts, before any
// evaluation could re-attach them): to the bit without pair contacts.
TEST(Outflow, TheWallHistoriesFollowTheirSpheres) {
  const std::string rough = "{k_n: 1.0e4, e_n: 0.7, tangential: {law: linear, k_t_ratio: 0.8, "
                            "friction: 0.3}, rolling: {law: epsd, friction: 0.05}}";
  for (const char* integrator : {"velocity_verlet", "event_rk4"}) {
    const Track with = run(scene_text(integrator, "none", true, false, false, rough));
    const Track without = run(scene_text(integrator, "none", false, false, false, rough));
    EXPECT_EQ(with.tallies[0].count, 16);
    for (const OutflowEvent& e : with.outflow) {
      const std::vector<Vec3>& a = with.x.at(e.id);
      for (std::size_t k = 0; k < a.size(); ++k)
        ASSERT_EQ(a[k], without.x.at(e.id)[k])
            << integrator << ", sphere " << e.id << ", step " << k;
    }
  }
}

TEST(Outflow, EventRk4AlsoLetsThemGo) {
  const Track with = run(scene_text("event_rk4", "verlet_list", true));
  const Track without = run(scene_text("event_rk4", "verlet_list", false));
  EXPECT_EQ(with.tallies[0].count, 16);
  double worst = 0.0;
  for (const OutflowEvent& e : with.outflow) {
    const std::vector<Vec3>& a = with.x.at(e.id);
    for (std::size_t k = 0; k < a.size(); ++k)
      worst = std::max(worst, (a[k] - without.x.at(e.id)[k]).norm());
  }
  EXPECT_LT(worst, 1e-12);
}

// What the leavers took, each at the state it left in (kinetic + potential, from the logged
// state), is the balance's `removed`, and with it the balance closes as the run without the
// outlet does: velocity Verlet's error in the dashpots' work, summed to first order at this step,
// 3.2e-4 of the initial energy in both (measured). They differ by the impacts the spheres of the
// run without the outlet still make on the wall below the outlet's plane (measured 2.7e-7 of the
// initial energy; limit 1e-6).
TEST(Outflow, WhatTheLeaversTookClosesTheEnergyBalance) {
  const Track with = run(scene_text("velocity_verlet", "cell_list", true, true));
  const Track without = run(scene_text("velocity_verlet", "cell_list", false, true));
  ASSERT_TRUE(with.energy && without.energy);
  double took = 0.0;
  for (const OutflowEvent& e : with.outflow)
    took += 0.5 * e.mass * e.velocity.squaredNorm() + e.mass * kG * e.position.z();
  const double scale = std::abs(with.energy->initial);
  std::printf("took %.9g J (balance says %.9g); balance error %.3g J with the outlet, %.3g J "
              "without; initial %.6g J\n",
              took, with.energy->removed, with.energy->error(), without.energy->error(),
              with.energy->initial);
  EXPECT_NEAR(with.energy->removed, took, 1e-12 * scale);
  EXPECT_NEAR(with.energy->error(), without.energy->error(), 1e-6 * scale);
}

// Region kinds: a box and a finite cylinder hold their boundaries; the half-space is the side
// its normal points to.
TEST(OutletRegion, BoxCylinderAndHalfSpaceContainWhatTheySay) {
  OutletRegion box;
  box.kind = OutletRegion::Kind::Box;
  box.min = Vec3(0, 0, 0);
  box.max = Vec3(1, 2, 3);
  EXPECT_TRUE(box.contains(Vec3(1, 2, 3)));
  EXPECT_TRUE(box.contains(Vec3(0.5, 0.5, 0.5)));
  EXPECT_FALSE(box.contains(Vec3(1.0000001, 1, 1)));
  OutletRegion cyl;
  cyl.kind = OutletRegion::Kind::Cylinder;
  cyl.base = Vec3(1, 1, 1);
  cyl.axis = Vec3(0, 0, 1);
  cyl.radius = 0.5;
  cyl.length = 2.0;
  EXPECT_TRUE(cyl.contains(Vec3(1.5, 1, 3)));
  EXPECT_FALSE(cyl.contains(Vec3(1.5, 1, 3.01)));
  EXPECT_FALSE(cyl.contains(Vec3(1.4, 1.4, 2)));
  EXPECT_FALSE(cyl.contains(Vec3(1, 1, 0.99)));
  OutletRegion half;
  half.point = Vec3(0, 0, 1);
  half.normal = Vec3(0, 0, -1);
  EXPECT_TRUE(half.contains(Vec3(5, -3, 1)));
  EXPECT_TRUE(half.contains(Vec3(5, -3, -100)));
  EXPECT_FALSE(half.contains(Vec3(0, 0, 1.0000001)));
}

// Refused with the key: a region of no known kind, a zero normal, two outlets of one name, a
// discharge file without outlets, a checkpoint with them.
TEST(OutletYaml, BadOutletsAreRefusedWithTheirKey) {
  const std::string base = scene_text("velocity_verlet", "none", false);
  const auto refused = [&](const std::string& extra, const std::string& expected) {
    try {
      const Scene s = parse_scene(base + extra, "bad_outlet.yaml");
      ADD_FAILURE() << "accepted: " << extra;
    } catch (const InputError& e) {
      EXPECT_NE(std::string(e.what()).find(expected), std::string::npos) << e.what();
    }
  };
  refused("outlets: [{name: a, region: {sphere: {centre: [0, 0, 0]}}}]\n",
          "outlets[0].region.sphere: unknown key");
  refused("outlets: [{name: a, region: {half_space: {point: [0, 0, 0], normal: [0, 0, 0]}}}]\n",
          "outlets[0].region.half_space.normal: must not be the zero vector");
  refused("outlets: [{name: a, region: {half_space: {point: [0, 0, 0], normal: [0, 0, -1]}}}, "
          "{name: a, region: {box: {min: [0, 0, 0], max: [1, 1, 1]}}}]\n",
          "outlets[1].name: 'a' names another outlet too");
  refused("outlets: [{name: a}]\n", "outlets[0].region: missing required key");
  refused("outlets: [{name: a, region: 5}]\n",
          "outlets[0].region: must hold exactly one of box, cylinder or half_space");
  refused(
      "outlets: [{name: 'a,b', region: {half_space: {point: [0, 0, -1], normal: [0, 0, -1]}}}]\n",
      "outlets[0].name: must not hold a comma");
  refused("outlets: [{name: up, region: {half_space: {point: [0, 0, 0], normal: [0, 0, 1]}}}]\n",
          "particles[0].position: starts inside outlet 'up'");
  refused("outputs: {discharge_csv: {file: out/d.csv}}\n",
          "outputs.discharge_csv: the scene has no outlets");
  refused("outlets: [{name: a, region: {half_space: {point: [0, 0, -1], normal: [0, 0, -1]}}}]\n"
          "checkpoint: {file: out/c.h5, every_steps: 10}\n",
          "checkpoint: not yet with outlets");
}

} // namespace

// The energy a scene can release, for any wall orientation and gravity direction: the drop
// along gravity its walls allow (a linear programme), hand-derived for a box under tilted
// gravity, unbounded on an inclined plane; and runs that must not be stopped as unstable:
// sliding down an incline, on a floor under tilted gravity, down a chute.
#include "contact/contact_forces.hpp"
#include "io/scene_yaml.hpp"
#include "scene/contact_models.hpp"
#include "scene/properties.hpp"
#include "simulation/simulation.hpp"
#include "test_helpers.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

using namespace vdem;

namespace {

Scene box_scene(const Vec3& gravity) {
  Scene s = parse_scene(test::ball_in_box_yaml("1.0e5"), "box");
  s.gravity = gravity;
  return s;
}

// A sphere resting on a plane through the origin inclined by theta about y, gravity down; the
// plane alone (inclined: true), or as the floor of a chute with two side walls.
Scene incline_scene(double theta_deg, bool side_walls) {
  const double t = theta_deg * std::numbers::pi / 180.0;
  Scene s = box_scene(Vec3(0, 0, -9.81));
  const Vec3 n(std::sin(t), 0.0, std::cos(t)); // up the slope is -x
  s.walls = {{Vec3::Zero(), n, "incline"}};
  if (side_walls) {
    s.walls.push_back({Vec3(0, -0.5, 0), Vec3::UnitY(), "left"});
    s.walls.push_back({Vec3(0, 0.5, 0), -Vec3::UnitY(), "right"});
  }
  s.particles[0].position = 0.1 * n; // touching, not overlapping (r = 0.1)
  s.particles[0].position += 1e-9 * n;
  s.end_time = 3.0;
  s.time_step.value = 2e-5;
  return s;
}

} // namespace

TEST(FallBound, BoxUnderStraightAndTiltedGravity) {
  // Straight down: the centre can fall to r above the floor, 0.5 - 0.1 = 0.4 m.
  EXPECT_NEAR(max_drop(box_scene(Vec3(0, 0, -9.81)), Vec3(0.5, 0.5, 0.5), 0.1), 0.4, 1e-12);
  // Tilted (0.3, 0, -9.81): the lowest reachable point is the edge x = 0.9, z = 0.1, and the
  // drop is g_hat . (0.4, 0, -0.4) = 0.4 (0.3 + 9.81) / |g| = 0.412039... m.
  const Vec3 g(0.3, 0.0, -9.81);
  EXPECT_NEAR(max_drop(box_scene(g), Vec3(0.5, 0.5, 0.5), 0.1), 0.4 * 10.11 / g.norm(), 1e-12);
  // A particle already at the lowest point has nothing to release.
  EXPECT_EQ(max_drop(box_scene(g), Vec3(0.9, 0.3, 0.1), 0.1), 0.0);
  // No gravity: no drop.
  EXPECT_EQ(max_drop(box_scene(Vec3::Zero()), Vec3(0.5, 0.5, 0.5), 0.1), 0.0);
}

TEST(FallBound, UnboundedWhereTheWallsDoNotStopTheFall) {
  EXPECT_TRUE(std::isinf(max_drop(incline_scene(2.0, false), Vec3(0, 0, 0.2), 0.1)));
  EXPECT_TRUE(std::isinf(max_drop(incline_scene(30.0, true), Vec3(0, 0, 0.2), 0.1)));
  Scene floor = box_scene(Vec3(0.3, 0.0, -9.81));
  floor.walls = {{Vec3::Zero(), Vec3::UnitZ(), "floor"}};
  EXPECT_TRUE(std::isinf(max_drop(floor, Vec3(0, 0, 0.2), 0.1)));
  // Straight gravity over that floor is bounded again.
  floor.gravity = Vec3(0, 0, -9.81);
  EXPECT_NEAR(max_drop(floor, Vec3(0, 0, 0.5), 0.1), 0.4, 1e-12);
}

TEST(FallBound, PhysicalRunsOnSlopesAreNotStoppedAsUnstable) {
  // A frictionless sphere slides down the plane with a = g sin(theta) from rest.
  for (const auto& [theta, sides] : {std::pair{2.0, false}, std::pair{3.0, false},
                                     std::pair{30.0, false}, std::pair{2.0, true}}) {
    SCOPED_TRACE(theta);
    const double angle = theta; // a lambda may not capture a structured binding before clang 16
    Scene s = incline_scene(theta, sides);
    Simulation sim = compose(s);
    std::visit(
        [&](auto& e) {
          ASSERT_NO_THROW(e.run(s.end_time));
          const double t = e.time();
          const double a = 9.81 * std::sin(angle * std::numbers::pi / 180.0);
          const Vec3 down_slope(std::cos(angle * std::numbers::pi / 180.0), 0.0,
                                -std::sin(angle * std::numbers::pi / 180.0));
          EXPECT_NEAR(e.particles().velocity[0].dot(down_slope), a * t, 1e-3 * a * t);
        },
        sim);
  }
  // Gravity tilted to (0.3, 0, -9.81) over a flat floor, as chute flows are set up.
  Scene s = box_scene(Vec3(0.3, 0.0, -9.81));
  s.walls = {{Vec3::Zero(), Vec3::UnitZ(), "floor"}};
  s.particles[0].position = Vec3(0, 0, 0.1 + 1e-9);
  s.end_time = 3.0;
  Simulation sim = compose(s);
  std::visit(
      [&](auto& e) {
        ASSERT_NO_THROW(e.run(s.end_time));
        EXPECT_NEAR(e.particles().velocity[0].x(), 0.3 * e.time(), 1e-3);
      },
      sim);
}

TEST(FallBound, EnergyBoundInATiltedBoxIsFinite) {
  // Bounded by the walls: the check stays on, at twice the energy the drop releases.
  const Scene s = box_scene(Vec3(0.3, 0.0, -9.81));
  const Particles p = make_particles(s);
  const auto forces = make_force_field(s, 1e-5);
  const double m = p.mass[0];
  EXPECT_NEAR(kinetic_energy_bound(s, p, *forces),
              2.0 * m * Vec3(0.3, 0, -9.81).norm() * (0.4 * 10.11 / Vec3(0.3, 0, -9.81).norm()),
              1e-12);
  EXPECT_TRUE(std::isinf(kinetic_energy_bound(incline_scene(2.0, false),
                                              make_particles(incline_scene(2.0, false)),
                                              *make_force_field(incline_scene(2.0, false), 1e-5))));
}

TEST(PairContact, CoincidentCentresAreRefusedWhenTheSceneIsRead) {
  const char* text = R"(materials: [{name: m, density: 2600}]
contact: {k_n: 1.0e5, e_n: 0.9}
particles:
  - {position: [0, 0, 0], radius: 0.1, material: m}
  - {position: [1, 0, 0], radius: 0.1, material: m}
  - {position: [0, 0, 0], radius: 0.05, material: m}
integrator: velocity_verlet
time_step: {value: 1.0e-6}
end_time: 1.0
)";
  try {
    parse_scene(text, "same.yaml");
    FAIL() << "not refused";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("particles[2].position: has the same centre as "
                                         "particles[0]"),
              std::string::npos)
        << e.what();
  }
}

TEST(PairContact, ZeroDistanceInARunGivesAFiniteForce) {
  // Should two centres meet during a run, the pair loop must not divide by zero.
  Scene s = box_scene(Vec3::Zero());
  s.walls.clear();
  Particles p;
  p.add(Vec3::Zero(), Vec3::Zero(), 0.1, 2600.0, 0, 0);
  p.add(Vec3::Zero(), Vec3::Zero(), 0.1, 2600.0, 0, 1);
  ContactForces<LsdTableModel> f(lsd_models(s).pair, lsd_models(s).wall, {}, Vec3::Zero(),
                                 make_neighbor_search(NeighborMethod::AllPairs, 0.0), 1, 1e-5);
  f.evaluate(p);
  EXPECT_TRUE(p.force[0].allFinite());
  EXPECT_NEAR(p.force[0].norm(), 1e5 * 0.2, 1e-9); // k_n x the whole overlap, 2 r
  EXPECT_EQ(p.force[0], -p.force[1]);
}

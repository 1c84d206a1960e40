// Walls that move as a whole (`motion`, walls/motion.hpp): pistons, vibrated floors, turning
// meshes. A run against a wall moving uniformly is the run against a wall at rest seen from the
// wall (Galilean invariance), for every integrator (its stages see the wall where it stands at
// their times) and law; a piston hits a sphere at rest at the time and with the speed the
// analytic solution gives, with and without a neighbour search; a vibrated floor throws a
// resting sphere off where its acceleration passes -g; a ball on a turning (meshed) turntable
// rolls round a circle at 2/7 of the table's rate; the moved mesh is the mesh written where it
// stands.
#include "io/scene_outputs.hpp"
#include "io/scene_yaml.hpp"
#include "io/vtk_output.hpp"
#include "scene/properties.hpp"
#include "simulation/simulation.hpp"
#include "test_helpers.hpp"
#include "test_vtk_helpers.hpp"
#include "walls/motion.hpp"
#include "walls/triangle_mesh.hpp"

#include <fmt/format.h>
#include <gtest/gtest.h>
#include <vtkCellData.h>
#include <vtkDataArray.h>

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <numbers>
#include <random>
#include <string>
#include <tuple>
#include <vector>

using namespace vdem;

namespace {

std::string vec(const Vec3& v) {
  return fmt::format("[{:.17g}, {:.17g}, {:.17g}]", v.x(), v.y(), v.z());
}

// A point's velocity is the rate of its position, for a motion that translates, vibrates and
// turns at once: a central difference of apply() over +-1e-6 s matches velocity_at() to its
// truncation (|x'''| h^2 / 6, some 1e-10 m/s here) and rounding (1e-16 m / 1e-6 s).
TEST(WallMotion, APointsVelocityIsTheRateOfItsPosition) {
  WallMotion m;
  m.velocity = {0.3, -0.1, 0.2};
  m.amplitude = {0.0, 0.002, 0.001};
  m.frequency = 15.0;
  m.angular_velocity = {0.5, 2.0, -1.0};
  m.center = {0.1, 0.2, -0.3};
  EXPECT_TRUE(m.moves());
  EXPECT_FALSE(WallMotion{}.moves());
  const Vec3 x0(0.4, -0.2, 0.5);
  EXPECT_EQ(m.apply(x0, 0.0), x0);
  for (const double t : {0.0, 0.013, 0.31, 1.7}) {
    const double h = 1e-6;
    const Vec3 rate = (m.apply(x0, t + h) - m.apply(x0, t - h)) / (2.0 * h);
    EXPECT_LT((rate - m.velocity_at(m.apply(x0, t), t)).norm(), 1e-8) << "t = " << t;
    // Rigid: distances from the (moving) centre are kept.
    EXPECT_NEAR((m.apply(x0, t) - m.center - m.displacement(t)).norm(), (x0 - m.center).norm(),
                1e-15);
  }
}

// Meshes moved to time t (TriangleWalls::move_to) are the meshes written where they then stand:
// one that translates and turns, one that only translates, one at rest, moved first to another
// time and then to t (each move starts from the corners at t = 0). The corners are the same
// expression either way, so they agree to the bit; the face normals are turned in one case and
// computed from the corners in the other, so at 2,000 random points the contact distances and
// nearest points agree to rounding (measured 8.9e-16 m; 1e-12 m allowed) and the normals to
// 1e-9.
TEST(WallMotion, AMovedMeshIsTheMeshWrittenWhereItStands) {
  TriangleMesh turning;
  weld_corners({{0, 0, 0},
                {1, 0, 0},
                {0, 1, 0},
                {1, 0, 0},
                {1, 1, 0.2},
                {0, 1, 0},
                {0, 0, 0},
                {0, 1, 0},
                {0, 0.5, 0.7}},
               turning);
  turning.motion.velocity = {0.2, 0.0, -0.1};
  turning.motion.angular_velocity = {0.3, -0.4, 1.2};
  turning.motion.center = {0.5, 0.5, 0.0};
  TriangleMesh sliding;
  weld_corners({{0, 0, 1}, {1, 0, 1.1}, {0, 1, 1}, {1, 0, 1.1}, {1, 1, 1}, {0, 1, 1}}, sliding);
  sliding.motion.amplitude = {0.0, 0.01, 0.02};
  sliding.motion.frequency = 3.0;
  sliding.motion.velocity = {-0.1, 0.0, 0.0};
  TriangleMesh still;
  weld_corners({{2, 0, 0}, {3, 0, 0}, {2, 1, 0.5}}, still);
  const std::vector<TriangleMesh> meshes = {turning, sliding, still};
  const std::vector<WallMotion> motions = {turning.motion, sliding.motion, still.motion};
  const double t = 0.77;
  TriangleWalls moving(meshes);
  moving.move_to(motions, 0.31);
  moving.move_to(motions, t);
  std::vector<TriangleMesh> there = meshes;
  for (TriangleMesh& m : there) {
    for (Vec3& v : m.vertices)
      v = m.motion.apply(v, t);
    m.motion = {};
  }
  const TriangleWalls standing(there);
  ASSERT_EQ(moving.size(), standing.size());
  for (std::size_t f = 0; f < moving.size(); ++f)
    ASSERT_EQ(moving.corners(f), standing.corners(f)) << "face " << f;
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> u(-1.0, 3.0);
  double worst = 0.0;
  for (int k = 0; k < 2000; ++k) {
    const Vec3 x(u(rng), u(rng), u(rng));
    for (std::size_t f = 0; f < moving.size(); ++f) {
      const auto a = moving.contact(f, x), b = standing.contact(f, x);
      worst = std::max({worst, std::abs(a.distance - b.distance), (a.point - b.point).norm()});
      ASSERT_LT((a.normal - b.normal).norm(), 1e-9) << "point " << k << " face " << f;
    }
  }
  std::printf("moved against written there: worst distance or point %.3g m\n", worst);
  EXPECT_LT(worst, 1e-12);
}

// A rotation as slow as 1e-170 rad/s is a rotation (its axis is found), not a NaN.
TEST(WallMotion, AVerySlowRotationStaysFinite) {
  WallMotion m;
  m.angular_velocity = {0.0, 1e-170, 1e-170};
  EXPECT_TRUE(m.rotation(5.0).allFinite());
  EXPECT_EQ(m.apply(Vec3(1, 2, 3), 5.0), Vec3(1, 2, 3));
}

// --- A uniformly moving floor is a floor at rest seen from it ---

const Vec3 kNormal = Vec3(1, -2, 2) / 3.0; // the floor's
const Vec3 kAlong = Vec3(2, 2, 1) / 3.0;   // in the floor
constexpr double kG = 9.81, kRadius = 0.005;

// A sphere dropped from 2 mm above a floor tilted to kNormal (gravity along -kNormal) with
// `velocity`, the floor moving at `floor` (a plane, or `mesh`: the floor as an 8-triangle
// square of 0.4 m around the landing point). law: frictionless, linear (with friction) or
// mindlin (Hertz + Mindlin). `second`: a second sphere 0.1 m along the floor and 1 mm higher,
// which gives the scene a Verlet list (skin 0.5 mm). (Level with the first, the two would land
// at the same instant: event_rk4 then meets both friction contacts' starts at once and, with
// friction, takes a step without locating their switch, which the two frames do differently.)
std::string floor_scene(const std::string& law, const std::string& integrator, const Vec3& velocity,
                        const Vec3& floor, bool mesh, bool second, double end_time = 0.05) {
  std::string contact, material;
  if (law == "linear") {
    contact = "{k_n: 1.0e5, e_n: 0.7, tangential: {law: linear, k_t_ratio: 0.8, damping: 0.5, "
              "friction: 0.3}}";
    material = "{name: glass, density: 2500}";
  } else if (law == "mindlin") {
    contact = "{law: hertz, e_n: 0.7, tangential: {law: mindlin, friction: 0.3}}";
    material = "{name: glass, density: 2500, youngs_modulus: 7.0e8, poisson_ratio: 0.25}";
  } else {
    contact = "{k_n: 1.0e5, e_n: 0.7}";
    material = "{name: glass, density: 2500}";
  }
  const std::string motion = fmt::format("motion: {{velocity: {}}}", vec(floor));
  std::string wall;
  if (mesh) {
    // The square's corners, edge midpoints and centre (0, 0 in the floor's own axes), in the
    // floor; the sphere lands at 3 mm from the centre, near the triangles' shared corner.
    const Vec3 e1 = kAlong, e2 = kNormal.cross(kAlong);
    std::string vs;
    for (int j = -1; j <= 1; ++j)
      for (int i = -1; i <= 1; ++i)
        vs += (vs.empty() ? "" : ", ") + vec(0.2 * i * e1 + 0.2 * j * e2);
    wall = fmt::format("{{mesh: {{vertices: [{}], faces: [[0, 1, 4], [0, 4, 3], [1, 2, 5], [1, 5, "
                       "4], [3, 4, 7], [3, 7, 6], [4, 5, 8], [4, 8, 7]], {}}}}}",
                       vs, motion);
  } else {
    wall = fmt::format("{{plane: {{point: [0, 0, 0], normal: {}, {}}}}}", vec(kNormal), motion);
  }
  const Vec3 x = (kRadius + 0.002) * kNormal + 0.003 * kAlong;
  std::string particles = fmt::format("{{position: {}, velocity: {}, radius: {}, material: glass}}",
                                      vec(x), vec(velocity), kRadius);
  if (second)
    particles += fmt::format(", {{position: {}, velocity: {}, radius: {}, material: glass}}",
                             vec(x + 0.1 * kAlong + 0.001 * kNormal), vec(velocity), kRadius);
  return fmt::format(R"(gravity: {}
materials: [{}]
contact: {}
walls: [{}]
particles: [{}]
neighbor_search: {{method: verlet_list, skin: 0.0005}}
integrator: {}
time_step: {{value: 2.0e-6}}
end_time: {}
)",
                     vec(-kG * kNormal), material, contact, wall, particles, integrator, end_time);
}

using FrameCase = std::tuple<std::string, std::string, bool>; // law, integrator, mesh

class MovingFloorFrame : public ::testing::TestWithParam<FrameCase> {};

// The floor moving at V (across and into its plane... and out again: V has a part along the
// normal, -0.05 m/s, and one along the floor) against the floor at rest with every velocity
// less V: every step, x_moving - V t = x_rest and v_moving - V = v_rest, to the rounding of the
// positions (0.05 s at 0.3 m/s: 1e-17 x 25,000 steps) and of the subtractions. The sphere lands,
// bounces and slides; with two spheres, the Verlet list's wall candidates follow the floor.
TEST_P(MovingFloorFrame, ARunOnAMovingFloorIsTheRunOnAFloorAtRestSeenFromIt) {
  const auto& [law, integrator, mesh] = GetParam();
  const Vec3 floor = 0.3 * kAlong - 0.05 * kNormal, u = -0.2 * kNormal + 0.1 * kAlong;
  for (const bool second : {false, true}) {
    const std::string name = fmt::format("{}_{}_{}_{}.yaml", law, integrator, mesh, second);
    const auto moving = test::trace_first_particle(
        floor_scene(law, integrator, u + floor, floor, mesh, second), "moving_" + name);
    const auto rest = test::trace_first_particle(
        floor_scene(law, integrator, u, Vec3::Zero(), mesh, second), "rest_" + name);
    ASSERT_EQ(moving.steps.size(), rest.steps.size());
    ASSERT_EQ(moving.steps.size(), 25000u);
    double dx = 0, dv = 0, dw = 0, landed = 0;
    for (std::size_t k = 0; k < moving.steps.size(); ++k) {
      const double t = 2.0e-6 * static_cast<double>(k + 1);
      const auto &a = moving.steps[k], &b = rest.steps[k];
      dx = std::max(dx, (a.x - floor * t - b.x).norm());
      dv = std::max(dv, (a.v - floor - b.v).norm());
      dw = std::max(dw, (a.w - b.w).norm());
      landed = std::max(landed, kRadius - b.x.dot(kNormal)); // deepest overlap at rest
    }
    std::printf("%s %s %s %s: max |x - V t - x_rest| %.3g m, |v - V - v_rest| %.3g m/s, spin "
                "%.3g rad/s (deepest overlap %.3g m)\n",
                law.c_str(), integrator.c_str(), mesh ? "mesh" : "plane",
                second ? "two spheres" : "one sphere", dx, dv, dw, landed);
    EXPECT_GT(landed, 1e-6); // it did land
    // Measured at most 6.4e-15 m, 2.0e-11 m/s and 2.5e-9 rad/s. Hertz + Mindlin under
    // event_rk4 is the exception: at an impact its friction force and limit grow from zero at a
    // fixed ratio, and which mode the contact starts in is decided at rounding level (the
    // kInstant rule, contact_forces.hpp), so the run is itself that sensitive: at rest, a drop
    // height changed by 1e-15 of itself moves the end velocity by 8e-6 m/s, and so does a floor
    // moving at 1e-8 m/s as much as one at 0.3 m/s (1.4e-5 m/s). Measured here 2.5e-8 m,
    // 3.4e-4 m/s and 6.5e-3 rad/s at worst over the run.
    const bool ill_conditioned = law == "mindlin" && integrator == "event_rk4";
    EXPECT_LT(dx, ill_conditioned ? 1e-7 : 1e-13);
    EXPECT_LT(dv, ill_conditioned ? 1e-3 : 2e-10);
    EXPECT_LT(dw, ill_conditioned ? 2e-2 : 2e-8);
  }
}

INSTANTIATE_TEST_SUITE_P(EveryLawIntegratorAndWall, MovingFloorFrame,
                         ::testing::Combine(::testing::Values("frictionless", "linear", "mindlin"),
                                            ::testing::Values("symplectic_euler", "velocity_verlet",
                                                              "adams_bashforth_mfix", "event_rk4"),
                                            ::testing::Bool()),
                         [](const auto& info) {
                           return std::get<0>(info.param) + "_" + std::get<1>(info.param) +
                                  (std::get<2>(info.param) ? "_mesh" : "_plane");
                         });

// --- A piston hits a sphere at rest ---

// No gravity; a sphere at rest 5 mm in front of a plane moving at V = 0.5 m/s along its normal
// (1, 2, -2) / 3. The plane meets it at t = 5 mm / V = 0.01 s and, a linear spring-dashpot being
// exact in restitution (the wall's mass infinite), sends it off at (1 + e) V along the normal.
// The sphere never moves before: without a search its fused pass must not skip it on a
// clearance measured when the wall was far; with a Verlet list (a second sphere far away) the
// wall's travel must rebuild the wall candidates, the skin (0.5 mm) being shorter than the gap.
TEST(Piston, HitsASphereAtRestAtTheTimeAndSpeedTheSolutionGives) {
  const Vec3 n = Vec3(1, 2, -2) / 3.0;
  const double v = 0.5, e = 0.8, gap = 0.005;
  for (const std::string integrator : {"velocity_verlet", "event_rk4"})
    for (const bool second : {false, true}) {
      const Vec3 x = (kRadius + gap) * n;
      const std::string text =
          fmt::format(R"(gravity: [0, 0, 0]
materials: [{{name: glass, density: 2500}}]
contact: {{k_n: 1.0e5, e_n: {}}}
walls: [{{plane: {{point: [0, 0, 0], normal: {}, motion: {{velocity: {}}}}}}}]
particles: [{{position: {}, radius: {}, material: glass}}{}]
neighbor_search: {{method: verlet_list, skin: 0.0005}}
integrator: {}
time_step: {{value: 1.0e-6}}
end_time: 0.012
)",
                      e, vec(n), vec(v * n), vec(x), kRadius,
                      second ? fmt::format(", {{position: {}, radius: {}, "
                                           "material: glass}}",
                                           vec(x + 0.05 * n + 0.2 * n.unitOrthogonal()), kRadius)
                             : "",
                      integrator);
      const Scene scene = parse_scene(text, "piston.yaml");
      Simulation sim = compose(scene);
      double touched = -1.0, left = -1.0;
      Vec3 last = Vec3::Zero();
      std::visit(
          [&](auto& en) {
            en.run(scene.end_time, [&](const auto& s) {
              const Particles& p = s.particles();
              if (touched < 0 && p.contacts[0] > 0)
                touched = s.time();
              if (touched >= 0 && left < 0 && p.contacts[0] == 0)
                left = s.time();
              last = p.velocity[0];
              return true;
            });
          },
          sim);
      std::printf("%s%s: touched at %.9g s (%.9g s), left at %.6g s at %.12g m/s ((1 + e) V = "
                  "%.9g)\n",
                  integrator.c_str(), second ? ", two spheres" : "", touched, gap / v, left,
                  last.dot(n), (1.0 + e) * v);
      // The first step at or past the meeting time: within one step of it.
      EXPECT_NEAR(touched, gap / v, 1.0e-6 + 1e-12) << integrator << " " << second;
      EXPECT_GT(left, touched);
      // velocity Verlet's dashpot sees the half-step velocity (measured 9.8e-5 of the speed);
      // event_rk4's is exact to its tolerances (measured 3.4e-11 of the speed).
      EXPECT_NEAR(last.dot(n), (1.0 + e) * v, (integrator == "event_rk4" ? 1e-8 : 1e-3) * v);
      EXPECT_LT((last - last.dot(n) * n).norm(), 1e-12);
    }
}

// --- A vibrated floor ---

struct Vibrated {
  double off = -1.0; // the time the sphere first left the floor, s (-1: never)
  EnergyBalance balance;
};
// A sphere resting on a floor z = 0 vibrated at A sin(2 pi f t) along z (f = 20 Hz) with
// Gamma = A (2 pi f)^2 / g, moving with it at the start, for 0.15 s: contact stiffness k_n,
// step dt, velocity Verlet, e_n = 0.5.
Vibrated vibrate(double gamma, double k_n, double dt) {
  const double f = 20.0, w = 2.0 * std::numbers::pi * f;
  const double a = gamma * kG / (w * w);
  const double mass = 2500.0 * 4.0 / 3.0 * std::numbers::pi * std::pow(kRadius, 3);
  const double delta = mass * kG / k_n;
  const std::string text = fmt::format(R"(gravity: [0, 0, -9.81]
materials: [{{name: glass, density: 2500}}]
contact: {{k_n: {}, e_n: 0.5}}
walls: [{{plane: {{point: [0, 0, 0], normal: [0, 0, 1], motion: {{amplitude: [0, 0, {:.17g}], frequency: {}}}}}}}]
particles: [{{position: [0, 0, {:.17g}], velocity: [0, 0, {:.17g}], radius: {}, material: glass}}]
integrator: velocity_verlet
time_step: {{value: {}}}
end_time: 0.15
allow_initial_overlap: true
energy: true
)",
                                       k_n, a, f, kRadius - delta, a * w, kRadius, dt);
  const Scene scene = parse_scene(text, "vibrated.yaml");
  Simulation sim = compose(scene);
  Vibrated out;
  std::visit(
      [&](auto& en) {
        en.run(scene.end_time, [&](const auto& s) {
          // Let go: the floor's push (the sphere's only contact force) has dropped to zero.
          if (out.off < 0 && !(s.particles().force[0].z() > 0.0))
            out.off = s.time();
          return true;
        });
        out.balance = *en.energy();
      },
      sim);
  return out;
}

// The floor carries the sphere while its acceleration stays above -g, pushing it with
// m (g + a_floor) (quasi-static: the spring's period, 0.72 ms at k_n = 1e5 N/m, is short beside
// the floor's 50 ms); with Gamma = 2 that push drops to zero where sin(2 pi f t) = 1 / Gamma, at
// t = 1 / (12 f) = 4.1667 ms, as for a rigid contact. Measured: the first step without a push at
// 4.166 ms (k_n = 1e5 N/m) and 4.167 ms (1e6 N/m), the steps of 1 us either side of it; limit
// two steps. (The overlap itself unwinds some 50 us later.) With Gamma = 0.5 the sphere never
// leaves the floor.
TEST(VibratedFloor, ThrowsARestingSphereOffWhereItsAccelerationPassesMinusG) {
  const double expected = std::asin(0.5) / (2.0 * std::numbers::pi * 20.0);
  const Vibrated soft = vibrate(2.0, 1.0e5, 1.0e-6), stiff = vibrate(2.0, 1.0e6, 1.0e-6);
  const Vibrated calm = vibrate(0.5, 1.0e5, 1.0e-6);
  std::printf("Gamma 2: let go at %.6g s (k_n 1e5), %.6g s (k_n 1e6), rigid contact %.6g s; "
              "Gamma 0.5: %s\n",
              soft.off, stiff.off, expected, calm.off < 0 ? "never let go" : "let go");
  EXPECT_NEAR(soft.off, expected, 2.0e-6);
  EXPECT_NEAR(stiff.off, expected, 2.0e-6);
  EXPECT_LT(calm.off, 0.0) << "let go at " << calm.off << " s";
}

// The balance the engine keeps closes with the floor's work counted as energy fed in, to the
// scheme's order: velocity Verlet's dashpot sees the half-step velocity, so the error of a run
// with impacts is of first order in the step (doc/physics.md section 15). Gamma = 2, the sphere
// bouncing on the floor for 0.15 s: measured 2.4e-7 J at 1 us and 1.2e-7 J at 0.5 us (the floor
// fed in 1.4e-4 J); limits: below 3e-3 of the work, and halving with the step (ratio 1.7-2.3).
TEST(VibratedFloor, TheFloorsWorkClosesTheEnergyBalanceToTheSchemesOrder) {
  const Vibrated coarse = vibrate(2.0, 1.0e5, 1.0e-6), fine = vibrate(2.0, 1.0e5, 5.0e-7);
  std::printf("floor's work %.6g J, balance error %.3g J at 1 us, %.3g J at 0.5 us\n",
              coarse.balance.boundary_work, coarse.balance.error(), fine.balance.error());
  EXPECT_GT(coarse.balance.boundary_work, 1e-5);
  EXPECT_LT(std::abs(coarse.balance.error()), 3e-3 * coarse.balance.boundary_work);
  const double ratio = coarse.balance.error() / fine.balance.error();
  EXPECT_GT(ratio, 1.7);
  EXPECT_LT(ratio, 2.3);
}

// --- A ball on a turntable ---

// A solid ball rolling without slip on a table turning at Omega about the vertical: its centre
// obeys dv/dt = (2/7) Omega z x v (from m dv/dt = F, I dw/dt = -r z x F and the no-slip
// condition v - r w x z = Omega z x x; I = 2/5 m r^2), so it runs round a circle at 2 Omega / 7
// at constant speed (a classical result: Burns, Am. J. Phys. 49, 56, 1981). Set down at x0 with
// the table's velocity there and no spin, it rolls from the start: the circle's centre is
// x0 - 7/2 x0 and its radius 3.5 |x0|. The table is a meshed square turning about z (a mesh
// motion); the ball crosses its triangles' edges. Over a quarter of the ball's period the
// velocity turns by pi/2 and keeps its speed to the tangential spring's small slip: measured
// 6e-5 rad and 4.4e-5 of the speed, 1.1e-5 m off the circle; allowed 2e-3 (of the speed and
// of the circle's radius).
TEST(Turntable, ABallRollsRoundACircleAtTwoSeventhsOfTheTablesRate) {
  const double omega = 10.0, x0 = 0.05, period = 7.0 * std::numbers::pi / omega;
  const double mass = 2500.0 * 4.0 / 3.0 * std::numbers::pi * std::pow(kRadius, 3);
  const double delta = mass * kG / 1.0e5;
  const std::string text =
      fmt::format(R"(gravity: [0, 0, -9.81]
materials: [{{name: glass, density: 2500}}]
contact: {{k_n: 1.0e5, e_n: 0.5, tangential: {{law: linear, k_t_ratio: 0.8, damping: 0.5, friction: 0.5}}}}
walls: [{{mesh: {{vertices: [[-0.5, -0.5, 0], [0.5, -0.5, 0], [0.5, 0.5, 0], [-0.5, 0.5, 0], [0.03, 0.01, 0]], faces: [[0, 1, 4], [1, 2, 4], [2, 3, 4], [3, 0, 4]], motion: {{angular_velocity: [0, 0, {}], center: [0, 0, 0]}}}}}}]
particles: [{{position: [{}, 0, {:.17g}], velocity: [0, {}, 0], radius: {}, material: glass}}]
integrator: velocity_verlet
time_step: {{value: 2.0e-5}}
end_time: {:.17g}
allow_initial_overlap: true
)",
                  omega, x0, kRadius - delta, omega * x0, kRadius, 0.25 * period);
  const auto trace = test::trace_first_particle(text, "turntable.yaml");
  ASSERT_FALSE(trace.steps.empty());
  const Vec3 centre(x0 - 3.5 * x0, 0, 0);
  double off_circle = 0.0;
  for (const auto& s : trace.steps)
    off_circle =
        std::max(off_circle, std::abs(Vec3(s.x.x() - centre.x(), s.x.y(), 0).norm() - 3.5 * x0));
  const Vec3 v = trace.steps.back().v;
  const double turned = std::atan2(-v.x(), v.y()); // from +y towards -x
  std::printf("turntable: velocity turned %.6g rad (pi/2 = %.6g), speed %.6g m/s (%.6g), off the "
              "circle by %.3g m\n",
              turned, 0.5 * std::numbers::pi, v.norm(), omega * x0, off_circle);
  EXPECT_NEAR(turned, 0.5 * std::numbers::pi, 2e-3);
  EXPECT_NEAR(v.norm(), omega * x0, 2e-3 * omega * x0);
  EXPECT_LT(off_circle, 2e-3 * 3.5 * x0);
}

// --- Input ---

std::string motion_scene(const std::string& wall) {
  return fmt::format(R"(gravity: [0, 0, -9.81]
materials: [{{name: glass, density: 2500}}]
contact: {{k_n: 1.0e5, e_n: 0.7}}
walls: [{}]
particles: [{{position: [0, 0, 0.1], radius: 0.005, material: glass}}]
integrator: velocity_verlet
time_step: {{value: 1.0e-5}}
end_time: 0.01
)",
                     wall);
}

TEST(WallMotionInput, AWrongMotionIsRefusedWithItsKey) {
  const std::string plane = "plane: {point: [0, 0, 0], normal: [0, 0, 1], motion: ";
  const std::vector<std::pair<std::string, std::string>> bad = {
      {"{" + plane + "[1, 2, 3]}}", "walls[0].plane.motion: must be a map"},
      {"{" + plane + "{speed: 1}}}", "walls[0].plane.motion"},
      {"{" + plane + "{amplitude: [0, 0, 0.001]}}}", "both amplitude (m) and frequency"},
      {"{" + plane + "{frequency: 10}}}", "both amplitude (m) and frequency"},
      {"{" + plane + "{amplitude: [0, 0, 0.001], frequency: -1}}}",
       "walls[0].plane.motion.frequency"},
      {"{" + plane + "{velocity: [0, 0, nan]}}}", "walls[0].plane.motion.velocity[2]"},
      {"{" + plane + "{amplitude: [0, 0, 0.001], frequency: 10000}}}",
       "walls[0].motion.frequency: a vibration at 10000 Hz takes 10 steps"},
      {"{" + plane + "{angular_velocity: [0, 0, 1], center: [0, 0, 0]}}}",
       "a plane translates only"},
      {"{cylinder: {point: [0, 0, 0], axis: [0, 0, 1], radius: 1, side: inside, motion: "
       "{angular_velocity: [1, 0, 0], center: [0, 0, 0]}}}",
       "a cylinder translates only"},
      {"{mesh: {vertices: [[0, 0, 0], [1, 0, 0], [0, 1, 0]], faces: [[0, 1, 2]], motion: "
       "{angular_velocity: [0, 0, 1]}}}",
       "both angular_velocity (rad/s) and center (m)"},
  };
  for (const auto& [wall, message] : bad) {
    try {
      parse_scene(motion_scene(wall), "bad.yaml");
      ADD_FAILURE() << "accepted " << wall;
    } catch (const InputError& e) {
      EXPECT_NE(std::string(e.what()).find(message), std::string::npos)
          << e.what() << "\nexpected: " << message;
      EXPECT_NE(std::string(e.what()).find("bad.yaml"), std::string::npos) << e.what();
    }
  }
}

// The series shows the walls where they stand: a moving scene writes walls.pvd with a frame per
// particle frame (at the same times), each with the wall where its motion has taken it and its
// velocity as surface_velocity; a scene whose walls stand still writes walls.vtp alone.
TEST(WallMotionOutput, TheWallsAreASeriesThatMovesWithTheirMotion) {
  const std::string dir = test::temp_path("vdem_wall_motion_vtk", "");
  std::filesystem::remove_all(dir);
  const std::string text = fmt::format(R"(gravity: [0, 0, -9.81]
materials: [{{name: glass, density: 2500}}]
contact: {{k_n: 1.0e5, e_n: 0.7}}
walls: [{{plane: {{point: [0, 0, 0], normal: [0, 0, 1], motion: {{velocity: [0, 0, 0.5]}}}}}}, {{mesh: {{vertices: [[0, 0, 1], [1, 0, 1], [0, 1, 1]], faces: [[0, 1, 2]], motion: {{velocity: [1, 0, 0], angular_velocity: [0, 0, 2], center: [0, 0, 1]}}}}}}]
particles: [{{position: [0.2, 0.2, 0.3], radius: 0.005, material: glass}}]
integrator: velocity_verlet
time_step: {{value: 1.0e-5}}
end_time: 0.1
outputs: {{vtk: {{folder: {}, every_time: 0.05}}}}
)",
                                       dir);
  const Scene scene = parse_scene(text, "moving_vtk.yaml");
  {
    SceneOutputs outputs(scene, resolve_time_step(scene), std::nullopt);
    Simulation sim = compose(scene);
    std::visit(
        [&](auto& e) {
          outputs.observe(0, e.time(), e.particles());
          e.run(scene.end_time, [&](const auto& en) {
            outputs.observe(en.steps(), en.time(), en.particles());
            return true;
          });
          outputs.write_last(e.steps(), e.time(), e.particles());
        },
        sim);
    outputs.finish();
  }
  namespace fs = std::filesystem;
  EXPECT_FALSE(fs::exists(fs::path(dir) / "walls.vtp"));
  ASSERT_TRUE(fs::exists(fs::path(dir) / "walls.pvd"));
  for (const auto& [k, t] : std::vector<std::pair<int, double>>{{0, 0.0}, {1, 0.05}, {2, 0.1}}) {
    const fs::path frame = fs::path(dir) / fmt::format("walls_{:06d}.vtp", k);
    ASSERT_TRUE(fs::exists(frame)) << frame;
    const auto data = test::read_vtp(frame.string());
    // The plane's polygon lies at z = 0.5 t; the mesh's first corner at (t, 0, 1) (it is the
    // centre of rotation, carried along by the translation).
    double plane_z = -1.0;
    bool corner = false;
    for (vtkIdType q = 0; q < data->GetNumberOfPoints(); ++q) {
      double x[3];
      data->GetPoint(q, x);
      if (std::abs(x[2] - 0.5 * t) < 1e-9)
        plane_z = x[2];
      corner = corner || (Vec3(x[0], x[1], x[2]) - Vec3(t, 0, 1)).norm() < 1e-9;
    }
    EXPECT_NEAR(plane_z, 0.5 * t, 1e-9) << "frame " << k;
    EXPECT_TRUE(corner) << "frame " << k;
    // Each cell's surface_velocity is its wall's velocity at that time: the plane's 0.5 m/s up,
    // the triangle's its motion's at its centre (the corners' mean), w x (x - c - d) + v.
    vtkDataArray* index = data->GetCellData()->GetArray("wall_index");
    vtkDataArray* velocity = data->GetCellData()->GetArray("surface_velocity");
    ASSERT_TRUE(index && velocity);
    const WallMotion& m = scene.meshes[0].motion;
    Vec3 centre = Vec3::Zero();
    for (const Vec3& v : scene.meshes[0].vertices)
      centre += m.apply(v, t) / 3.0;
    int seen = 0;
    for (vtkIdType c = 0; c < data->GetNumberOfCells(); ++c) {
      const double* u = velocity->GetTuple3(c);
      const Vec3 expect = index->GetTuple1(c) == 0 ? Vec3(0, 0, 0.5) : m.velocity_at(centre, t);
      EXPECT_LT((Vec3(u[0], u[1], u[2]) - expect).norm(), 1e-12) << "frame " << k << " cell " << c;
      ++seen;
    }
    EXPECT_EQ(seen, 2);
  }
}

} // namespace

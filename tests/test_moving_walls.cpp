// Walls whose surface moves in its plane (conveyor belts, `surface_velocity`): the contact feels
// the particle's velocity less the surface's. A run on a belt is the run on a wall at rest seen
// from the belt (Galilean invariance), for every integrator and tangential law; the belt's work
// closes the energy balance and matches rigid-body theory; a frictionless contact ignores it.
#include "io/scene_yaml.hpp"
#include "scene/properties.hpp"
#include "simulation/simulation.hpp"
#include "test_helpers.hpp"

#include <fmt/format.h>
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <optional>
#include <string>
#include <tuple>
#include <vector>

using namespace vdem;

namespace {

// A floor tilted to n = (1, -2, 2) / 3 with gravity along -n, and an in-plane belt direction.
const Vec3 kNormal = Vec3(1, -2, 2) / 3.0;
const Vec3 kAlong = Vec3(2, 2, 1) / 3.0;    // in the floor (n . a = 0)
const Vec3 kAcross = kNormal.cross(kAlong); // in the floor too
constexpr double kG = 9.81, kRadius = 0.005, kDensity = 2500.0, kKn = 1.0e5;

std::string vec(const Vec3& v) {
  return fmt::format("[{:.17g}, {:.17g}, {:.17g}]", v.x(), v.y(), v.z());
}

// The sphere resting on the floor (its overlap m g / k_n, or the Hertz one at rest, whatever the
// law: allow_initial_overlap), moving at `velocity`; the floor's surface at `belt`. The step is
// given in seconds: a Hertz step from fraction_of_collision_time follows the particles' speeds,
// which differ between the two frames.
std::string scene_text(const std::string& law, const std::string& integrator, const Vec3& velocity,
                       const Vec3& belt, double end_time, bool energy = false, double dt = 1.0e-6) {
  const double mass = kDensity * 4.0 / 3.0 * M_PI * std::pow(kRadius, 3);
  std::string contact, material;
  double delta = 0;
  if (law == "linear") {
    contact = "{k_n: 1.0e5, e_n: 0.7, tangential: {law: linear, k_t_ratio: 0.8, damping: 0.5, "
              "friction: 0.3}}";
    material = "{name: glass, density: 2500}";
    delta = mass * kG / kKn;
  } else if (law == "mindlin") {
    contact = "{law: hertz, e_n: 0.7, tangential: {law: mindlin, friction: 0.3}}";
    material = "{name: glass, density: 2500, youngs_modulus: 7.0e8, poisson_ratio: 0.25}";
    // Hertz at rest: m g = 4/3 E* sqrt(R) delta^1.5, the wall rigid: E* = E / (1 - nu^2).
    const double e_star = 7.0e8 / (1.0 - 0.25 * 0.25);
    delta = std::pow(mass * kG / (4.0 / 3.0 * e_star * std::sqrt(kRadius)), 2.0 / 3.0);
  } else { // frictionless
    contact = "{k_n: 1.0e5, e_n: 0.7}";
    material = "{name: glass, density: 2500}";
    delta = mass * kG / kKn;
  }
  const Vec3 x = (kRadius - delta) * kNormal + Vec3(0.01, 0.02, 0.0); // above the floor's point
  return fmt::format(R"(gravity: {}
materials: [{}]
contact: {}
walls: [{{plane: {{point: [0.01, 0.02, 0.0], normal: {}, surface_velocity: {}}}}}]
particles: [{{position: {}, velocity: {}, radius: {}, material: glass}}]
integrator: {}
time_step: {{value: {}}}
end_time: {}
allow_initial_overlap: true
energy: {}
)",
                     vec(-kG * kNormal), material, contact, vec(kNormal), vec(belt), vec(x),
                     vec(velocity), kRadius, integrator, dt, end_time, energy ? "true" : "false");
}

// Every step's state, and the energy balance at the end (when kept).
using Sample = test::FirstParticleSample;
using BeltRun = test::FirstParticleTrace;
BeltRun run(const std::string& text, const std::string& name) {
  return test::trace_first_particle(text, name);
}

using Combination = std::tuple<std::string, std::string>; // law, integrator

class BeltFrame : public ::testing::TestWithParam<Combination> {};

// The sphere at rest on a belt at U against the same sphere sliding at -U on a floor at rest:
// seen from the belt the two runs are one (the belt frame moves uniformly, gravity is the
// same). The sphere also crosses the belt (velocity along kAcross), so the slip turns as it
// decays. Every step: v_belt - U = v_floor and the spins agree, to the rounding of the
// subtraction each evaluation makes (relative velocities of 0.2 m/s carried through 30,000
// steps: measured 4.4e-13 to 1.2e-12 m/s and 4.6e-12 to 1.7e-11 rad/s; limits 1e-11 m/s and
// 1e-10 rad/s), and the distance to the floor to the rounding of the positions.
TEST_P(BeltFrame, ARunOnABeltIsTheRunOnAFloorAtRestSeenFromTheBelt) {
  const auto& [law, integrator] = GetParam();
  const Vec3 belt = 0.2 * kAlong, across = 0.05 * kAcross;
  const double end = 0.03; // past the slip time 2 |U| / (7 mu g) = 0.019 s
  const BeltRun on_belt = run(scene_text(law, integrator, across, belt, end), "belt.yaml");
  const BeltRun on_floor =
      run(scene_text(law, integrator, across - belt, Vec3::Zero(), end), "floor.yaml");
  ASSERT_EQ(on_belt.steps.size(), on_floor.steps.size());
  ASSERT_GT(on_belt.steps.size(), 1000u);
  double dv = 0, dw = 0, dn = 0;
  for (std::size_t k = 0; k < on_belt.steps.size(); ++k) {
    const Sample &a = on_belt.steps[k], &b = on_floor.steps[k];
    dv = std::max(dv, (a.v - belt - b.v).norm());
    dw = std::max(dw, (a.w - b.w).norm());
    dn = std::max(dn, std::abs((a.x - b.x).dot(kNormal)));
  }
  const Sample& last = on_belt.steps.back();
  std::printf("%s %s: max |v_belt - U - v_floor| %.3g m/s, |w_belt - w_floor| %.3g rad/s, "
              "normal position %.3g m; final lab speed along the belt %.6g m/s, spin %.6g rad/s\n",
              law.c_str(), integrator.c_str(), dv, dw, dn, last.v.dot(kAlong), last.w.norm());
  // event_rk4 locates the slip -> stick switch by iteration, to a few 1e-6 of a step, at times
  // that differ between the frames by that much: the spin by its rate 2.5 mu g / r = 1471
  // rad/s^2 times ~2e-12 s (measured 3.0e-9 rad/s, 6.1e-12 m/s).
  const bool located = integrator == "event_rk4";
  EXPECT_LT(dv, located ? 5e-11 : 1e-11);
  EXPECT_LT(dw, located ? 2e-8 : 1e-10);
  EXPECT_LT(dn, 1e-15);
  if (law != "frictionless") {
    // The belt has carried the sphere up to rolling on it: along the belt, 2/7 of its speed
    // (the lever r - delta/2 and the sticking oscillation shift that by < 1 %).
    EXPECT_NEAR(last.v.dot(kAlong), 2.0 / 7.0 * 0.2, 0.01 * 0.2);
    EXPECT_GT(last.w.norm(), 0.5 * 0.2 / kRadius);
  } else {
    // Frictionless: the belt drives nothing; the sphere slides on at its own velocity.
    EXPECT_LT((last.v - across).norm(), 1e-12);
    EXPECT_EQ(last.w, Vec3::Zero());
  }
}

INSTANTIATE_TEST_SUITE_P(EveryLawAndIntegrator, BeltFrame,
                         ::testing::Combine(::testing::Values("linear", "mindlin"),
                                            ::testing::Values("symplectic_euler", "velocity_verlet",
                                                              "adams_bashforth_mfix", "event_rk4")),
                         [](const auto& info) {
                           return std::get<0>(info.param) + "_" + std::get<1>(info.param);
                         });

// Frictionless, the surface's motion does not enter the contact at all: the run is the one on a
// floor at rest, bit for bit (no subtraction, so no rounding of one).
TEST(Belt, AFrictionlessContactIgnoresTheSurfacesMotionToTheBit) {
  const Vec3 v = 0.05 * kAcross;
  const BeltRun on_belt =
      run(scene_text("frictionless", "velocity_verlet", v, 0.2 * kAlong, 0.01), "belt.yaml");
  const BeltRun on_floor =
      run(scene_text("frictionless", "velocity_verlet", v, Vec3::Zero(), 0.01), "floor.yaml");
  ASSERT_EQ(on_belt.steps.size(), on_floor.steps.size());
  for (std::size_t k = 0; k < on_belt.steps.size(); ++k) {
    ASSERT_EQ(on_belt.steps[k].x, on_floor.steps[k].x) << "step " << k;
    ASSERT_EQ(on_belt.steps[k].v, on_floor.steps[k].v) << "step " << k;
  }
}

// A sphere set down at rest on a belt at U: while it slides the belt pulls it with mu m g
// along U, and the slip u - a w - U (a = r - delta/2, the lever) closes at mu g (1 + 2.5 q^2),
// q = a / r, so the belt works mu m g U t_s = m U^2 / (1 + 2.5 q^2) (2/7 m U^2 for q = 1); the
// sphere keeps m U^2 / (2 (1 + 2.5 q^2)) as kinetic energy and sliding dissipates the rest.
// After t_s the sticking spring swings with its force at most mu m g, so the belt's work
// differs from that by at most mu m g U 2 / omega_t (one half-period's pull, either sign).
// The balance the engine keeps closes with the belt's work counted as energy fed in.
TEST(Belt, TheBeltsWorkClosesTheEnergyBalanceAndMatchesRigidBodyTheory) {
  const double u = 0.2, mu = 0.3;
  const double mass = kDensity * 4.0 / 3.0 * M_PI * std::pow(kRadius, 3);
  const double q = (kRadius - 0.5 * mass * kG / kKn) / kRadius;
  const double work = mass * u * u / (1.0 + 2.5 * q * q);
  const double k_t = 0.8 * kKn, omega_t = std::sqrt(k_t / mass * (1.0 + 2.5 * q * q));
  const double swing = mu * mass * kG * u * 2.0 / omega_t;
  const BeltRun r =
      run(scene_text("linear", "velocity_verlet", Vec3::Zero(), u * kAlong, 0.03, true),
          "belt_energy.yaml");
  ASSERT_TRUE(r.energy);
  const EnergyBalance& e = *r.energy;
  std::printf("belt's work %.9g J (rigid-body theory %.9g, sticking swing %.3g); kinetic %.9g + "
              "rotational %.9g; dissipated %.9g; balance error %.3g J\n",
              e.boundary_work, work, swing, e.kinetic_translational, e.kinetic_rotational,
              e.dissipated(), e.error());
  EXPECT_NEAR(e.boundary_work, work, swing);
  EXPECT_NEAR(e.kinetic_translational + e.kinetic_rotational, 0.5 * work, swing);
  // The same run seen from the belt (the sphere sliding at -U on a floor at rest) dissipates
  // the same (relative velocities only) and its balance has the same error: velocity Verlet's
  // trapezoid on the belt's power F . U is U . m dv, the momentum the scheme gives the sphere,
  // so the frames differ by rounding only (measured 6e-19 and 1.3e-19 J, 4e-14 of the work;
  // limits 1e-12 of it). That error itself is of first order in the step, and is the floor's
  // too: the friction force jumps to mu m g within the first step (k_t U dt > mu m g), a jump
  // the scheme's weights cannot integrate to second order (doc/physics.md section 15; 7.8e-10 J
  // at 2e-6 s and 3.9e-10 J at 1e-6 s, measured when this test was written; limit below 1e-4
  // of the work at 1e-6 s, 2.6e-5 measured).
  const BeltRun f =
      run(scene_text("linear", "velocity_verlet", -u * kAlong, Vec3::Zero(), 0.03, true),
          "floor_energy.yaml");
  ASSERT_TRUE(f.energy);
  std::printf("seen from the belt: dissipated %.9g J (%.3g J apart), balance error %.3g J (%.3g J "
              "apart)\n",
              f.energy->dissipated(), e.dissipated() - f.energy->dissipated(), f.energy->error(),
              e.error() - f.energy->error());
  EXPECT_EQ(f.energy->boundary_work, 0.0);
  EXPECT_NEAR(e.dissipated(), f.energy->dissipated(), 1e-12 * work);
  EXPECT_NEAR(e.error(), f.energy->error(), 1e-12 * work);
  EXPECT_LT(std::abs(e.error()), 1e-4 * work);
}

} // namespace

// The speed the step checks assume a particle can reach adds the belt's: a sphere set down at
// rest on a belt at U can be carried to U before it meets anything.
TEST(Belt, TheReachableSpeedIncludesTheBeltsWhereFrictionDrives) {
  const Vec3 belt = 0.2 * kAlong;
  const Scene rough =
      parse_scene(scene_text("linear", "velocity_verlet", Vec3::Zero(), belt, 0.01), "rough.yaml");
  const Scene at_rest = parse_scene(
      scene_text("linear", "velocity_verlet", Vec3::Zero(), Vec3::Zero(), 0.01), "rest.yaml");
  const Scene smooth = parse_scene(
      scene_text("frictionless", "velocity_verlet", Vec3::Zero(), belt, 0.01), "smooth.yaml");
  const double base = reachable_speed(at_rest, at_rest.particles[0]);
  EXPECT_DOUBLE_EQ(reachable_speed(rough, rough.particles[0]), base + 0.2);
  EXPECT_DOUBLE_EQ(reachable_speed(smooth, smooth.particles[0]), base);
}

// The integrators' stability limits against their closed forms, and the pre-run step check of a
// scene for each law (every law states its frequency: none is skipped).
#include "io/scene_yaml.hpp"
#include "scene/properties.hpp"
#include "scene/stability.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

using namespace vdem;

TEST(StabilityLimit, VelocityVerletAndSymplecticEulerMatchTheClosedForm) {
  // Velocity Verlet on the damped oscillator: omega0 dt <= 2 (sqrt(1 + zeta^2) - zeta); past it
  // an oscillation grows at once, so the 1 %-per-contact criterion sits within 1 % of it.
  for (double zeta : {0.0, 0.1, 0.2153, 0.5}) {
    const double closed = 2.0 * (std::sqrt(1.0 + zeta * zeta) - zeta);
    EXPECT_NEAR(stability_limit(IntegratorKind::VelocityVerlet, zeta), closed, 0.01 * closed)
        << zeta;
  }
  // Undamped, symplectic Euler has the same interval |omega0 dt| < 2.
  EXPECT_NEAR(stability_limit(IntegratorKind::SymplecticEuler, 0.0), 2.0, 0.02);
}

TEST(StabilityLimit, Rk4ReachesTwoRootTwoAdamsBashforthStaysBelowVerlet) {
  // RK4's stability interval on the imaginary axis ends at 2 sqrt(2).
  EXPECT_NEAR(stability_limit(IntegratorKind::EventRk4, 0.0), 2.0 * std::numbers::sqrt2, 0.01);
  for (double zeta : {0.0, 0.1, 0.5}) {
    const double ab = stability_limit(IntegratorKind::AdamsBashforthMfix, zeta);
    EXPECT_LT(ab, stability_limit(IntegratorKind::VelocityVerlet, zeta)) << zeta;
    // The limit is where an oscillation grows by 1 % per contact: just below it, less; above, more.
    EXPECT_LE(growth_per_contact(IntegratorKind::AdamsBashforthMfix, 0.99 * ab, zeta), 1.01);
    EXPECT_GT(growth_per_contact(IntegratorKind::AdamsBashforthMfix, 1.01 * ab, zeta), 1.01);
  }
  // Undamped, MFIX's Adams-Bashforth grows at every step: its limit is a practical one.
  EXPECT_GT(amplification(IntegratorKind::AdamsBashforthMfix, 0.1, 0.0), 1.0);
  EXPECT_LT(stability_limit(IntegratorKind::AdamsBashforthMfix, 0.0), 0.5);
}

namespace {
const char* kWallBounce = R"(gravity: [0, 0, -9.81]
materials: [{name: m, density: 2600, youngs_modulus: 7.0e10, poisson_ratio: 0.3}]
contact: {k_n: 1.0e5, e_n: 0.5}
walls: [{plane: {point: [0, 0, 0], normal: [0, 0, 1]}}]
particles: [{position: [0, 0, 0.5], velocity: [0, 0, -1.0], radius: 0.01, material: m}]
integrator: velocity_verlet
time_step: {value: 1.0e-6}
end_time: 1.0
)";
} // namespace

TEST(StepCheck, LinearContactAgainstHandDerivedFrequency) {
  Scene s = parse_scene(kWallBounce, "bounce");
  const double m = 2600.0 * 4.0 / 3.0 * std::numbers::pi * 1e-6;
  const StepAssessment a = assess_time_step(s);
  ASSERT_TRUE(a.applies);
  EXPECT_NEAR(a.omega0, std::sqrt(1e5 / m), 1e-9 * a.omega0);
  EXPECT_NEAR(a.zeta, 0.21545376196624680, 1e-12);
  EXPECT_NEAR(a.max_stable_dt, a.limit / a.omega0, 1e-18);
  EXPECT_TRUE(a.stable());
  s.time_step.value = 1.2 * a.max_stable_dt;
  EXPECT_FALSE(assess_time_step(s).stable());
  ASSERT_FALSE(stability_problems(s).empty());
  EXPECT_NE(stability_problems(s).front().find("unstable step"), std::string::npos);
}

TEST(StepCheck, HertzContactIsCheckedAtTheFastestImpact) {
  // Hertz stiffens with overlap: the check linearises it at the deepest overlap of the fastest
  // impact the scene allows (initial speed plus the fall to the floor).
  Scene s = parse_scene(kWallBounce, "bounce");
  s.contact.law = NormalLaw::Hertz;
  s.contact.k_n = s.contact.k_n_wall = 0.0;
  const double m = 2600.0 * 4.0 / 3.0 * std::numbers::pi * 1e-6, r = 0.01;
  const double v = std::sqrt(1.0 + 2.0 * 9.81 * (0.5 - r));
  EXPECT_NEAR(reachable_speed(s, s.particles[0]), v, 1e-12);
  const double estar = 7e10 / (1 - 0.09);
  const double dmax = std::pow(15.0 * m * v * v / (16.0 * estar * std::sqrt(r)), 0.4);
  const double omega0 = std::sqrt(2.0 * estar * std::sqrt(r * dmax) / m);
  const StepAssessment a = assess_time_step(s);
  ASSERT_TRUE(a.applies) << "a Hertz scene must get a step check";
  EXPECT_NEAR(a.omega0, omega0, 1e-9 * omega0);
  s.time_step.value = 1.5 * a.max_stable_dt;
  EXPECT_FALSE(stability_problems(s).empty());
  // Released slower, the contact is softer and a longer step is stable.
  Scene slow = parse_scene(kWallBounce, "bounce");
  slow.contact = s.contact;
  slow.particles[0].position.z() = 0.02;
  slow.particles[0].velocity.setZero();
  EXPECT_GT(assess_time_step(slow).max_stable_dt, a.max_stable_dt);
}

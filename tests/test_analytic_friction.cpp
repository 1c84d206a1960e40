// The friction references (analytic/oblique_impact.hpp, analytic/slip_roll.hpp): the rigid-body
// closed forms against hand values and invariants, and the fine integration of one oblique
// contact against the closed forms where they hold, against itself (convergence), and against
// the invariants of the model (energy, the Coulomb impulse bound, the small-angle limit).
// doc/physics.md section 10 derives what is checked.
#include "analytic/oblique_impact.hpp"
#include "analytic/slip_roll.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>
#include <stdexcept>
#include <vector>

using namespace vdem;
using namespace vdem::analytic;

namespace {

constexpr double kPi = std::numbers::pi;
double deg(double d) {
  return d * kPi / 180.0;
}

// Thornton, Cummins and Cleary's sphere: R = 25 mm, 2650 kg/m^3, E = 70 GPa, nu = 0.3 on a rigid
// wall, mu = 0.1, 5 m/s; the linear law with k_t / k_n = 2 (1 - nu) / (2 - nu).
constexpr double kR = 0.025, kNu = 0.3, kE = 70e9, kSpeed = 5.0;
const double kMass = 2650.0 * 4.0 / 3.0 * kPi * kR * kR * kR;
const Sphere kSphere{kMass, kR};
const double kEstar = kE / (1.0 - kNu * kNu);
const double kGstar = kE / (2.0 * (2.0 - kNu) * (1.0 + kNu));

ObliqueContact linear_contact(double e_n = 1.0, EndOfContact end = EndOfContact::Pull) {
  ObliqueContact c;
  c.k_n = 1e7;
  c.k_t = c.k_n * 2.0 * (1.0 - kNu) / (2.0 - kNu);
  c.e_n = e_n;
  c.mu = 0.1;
  c.end = end;
  return c;
}
ObliqueContact hertz_contact(double e_n = 1.0, EndOfContact end = EndOfContact::Pull) {
  ObliqueContact c;
  c.hertz = true;
  c.e_star = kEstar;
  c.g_star = kGstar;
  c.e_n = e_n;
  c.mu = 0.1;
  c.end = end;
  return c;
}
Incidence at_angle(double degrees, double speed = kSpeed) {
  return {speed * std::cos(deg(degrees)), speed * std::sin(deg(degrees))};
}
const char* name(const ObliqueContact& c) {
  return c.hertz ? (c.end == EndOfContact::Clamp ? "hertz-clamp" : "hertz-pull")
                 : (c.end == EndOfContact::Clamp ? "linear-clamp" : "linear-pull");
}
constexpr double kSteps = 400; // per undamped half period (linear) or elastic Hertz duration

} // namespace

// ---- rigid-body closed forms -------------------------------------------------------------------

TEST(RigidObliqueImpact, SphereOnAWallByHand) {
  // m = 1 kg, r = 10 mm, v_n = 1, mu = 0.1, e = 0.5: mu (1 + e) v_n = 0.15 m/s.
  const Sphere s{1.0, 0.01};
  const RigidOblique slide = rigid_oblique_impact(s, wall(), {1.0, 2.0}, 0.1, 0.5);
  EXPECT_TRUE(slide.slides_throughout); // 2 >= 3.5 x 0.15 = 0.525
  EXPECT_DOUBLE_EQ(slide.kappa, 3.5);
  EXPECT_DOUBLE_EQ(slide.normal_impulse, 1.5);
  EXPECT_DOUBLE_EQ(slide.tangential_impulse, -0.15);
  EXPECT_DOUBLE_EQ(slide.v_n, 0.5);
  EXPECT_DOUBLE_EQ(slide.v_t, 1.85);
  EXPECT_DOUBLE_EQ(slide.w1, 37.5); // 5/2 x 0.15 / 0.01
  EXPECT_DOUBLE_EQ(slide.w2, 0.0);
  EXPECT_DOUBLE_EQ(slide.slip, 2.0 - 0.525);
  // Below 0.525 m/s of slip the rigid sphere leaves rolling, with 5/7 of its tangential speed.
  const RigidOblique roll = rigid_oblique_impact(s, wall(), {1.0, 0.3}, 0.1, 0.5);
  EXPECT_FALSE(roll.slides_throughout);
  EXPECT_DOUBLE_EQ(roll.v_t, 0.3 * 5.0 / 7.0);
  EXPECT_NEAR(roll.v_t - 0.01 * roll.w1, 0.0, 1e-15);
  EXPECT_DOUBLE_EQ(roll.slip, 0.0);
  // A backspin that exactly cancels the slip: no tangential impulse at all.
  const RigidOblique none = rigid_oblique_impact(s, wall(), {1.0, 0.3, 30.0}, 0.1, 0.5);
  EXPECT_DOUBLE_EQ(none.tangential_impulse, 0.0);
  EXPECT_DOUBLE_EQ(none.w1, 30.0);
}

TEST(RigidObliqueImpact, UnequalSpheresByHand) {
  // m1 = 1, m2 = 3 (m* = 0.75), r1 = 10 mm, r2 = 20 mm, v_n = 1, v_t = 2, mu = 0.1, e = 0.5.
  const Sphere a{1.0, 0.01}, b{3.0, 0.02};
  const RigidOblique r = rigid_oblique_impact(a, b, {1.0, 2.0}, 0.1, 0.5);
  EXPECT_DOUBLE_EQ(r.kappa, 3.5); // 1 + m* (5/(2 m1) + 5/(2 m2)) for any two solid spheres
  EXPECT_TRUE(r.slides_throughout);
  EXPECT_DOUBLE_EQ(r.normal_impulse, 1.125);
  EXPECT_DOUBLE_EQ(r.tangential_impulse, -0.1125);
  EXPECT_DOUBLE_EQ(r.v_t, 2.0 - 0.15);
  EXPECT_DOUBLE_EQ(r.w1, 28.125); // 5 x 0.1125 / (2 x 1 x 0.01)
  EXPECT_DOUBLE_EQ(r.w2, 4.6875); // 5 x 0.1125 / (2 x 3 x 0.02)
  // Each sphere's own spin change adds up to the slip change kappa P_t / m*.
  EXPECT_NEAR(r.slip, 2.0 - 0.15 - 0.01 * 28.125 - 0.02 * 4.6875, 1e-15);
  EXPECT_NEAR(r.slip, 2.0 - 3.5 * 0.15, 1e-15);
}

TEST(RigidObliqueImpact, ZeroRelativeSurfaceVelocityMeansNoFriction) {
  // Chung and Ooi's test 7: equal spheres, counter-rotating so that the surfaces do not slip.
  const Sphere a{1.0, 0.1};
  const RigidOblique r = rigid_oblique_impact(a, a, {0.4, 0.0, 5.0, -5.0}, 0.4, 0.5);
  EXPECT_DOUBLE_EQ(r.slip_in, 0.0);
  EXPECT_DOUBLE_EQ(r.tangential_impulse, 0.0);
  EXPECT_DOUBLE_EQ(r.w1, 5.0);
  EXPECT_DOUBLE_EQ(r.w2, -5.0);
}

TEST(RigidObliqueImpact, MawBarberFawcettSlidingBranch) {
  // Without initial spin on a wall: psi1 >= 7 slides throughout, psi2 = psi1 - 7, Omega = 5.
  const Sphere s{0.2, 0.025};
  for (double e : {0.5, 1.0})
    for (double psi1 : {7.001, 8.0, 20.0}) {
      const double mu = 0.1, v_n = 3.0;
      const double v_t = psi1 * mu * (1.0 + e) * v_n / 2.0;
      const RigidOblique r = rigid_oblique_impact(s, wall(), {v_n, v_t}, mu, e);
      const MbfVariables m = mbf_variables(v_n, r.slip_in, r.slip, s.radius, r.w1, mu, e);
      EXPECT_TRUE(r.slides_throughout) << psi1;
      EXPECT_NEAR(m.psi1, psi1, 1e-14 * psi1);
      EXPECT_NEAR(m.psi2, psi1 - 7.0, 1e-13 * psi1);
      EXPECT_NEAR(m.omega, 5.0, 1e-14);
    }
  // Just below psi1 = 7 the slip stops: psi2 = 0, Omega = 5/7 psi1.
  const RigidOblique r =
      rigid_oblique_impact(s, wall(), {3.0, 6.9 * 0.1 * 2.0 * 3.0 / 2.0}, 0.1, 1);
  EXPECT_FALSE(r.slides_throughout);
  const MbfVariables m = mbf_variables(3.0, r.slip_in, r.slip, 0.025, r.w1, 0.1, 1.0);
  EXPECT_DOUBLE_EQ(m.psi2, 0.0);
  EXPECT_NEAR(m.omega, 6.9 * 5.0 / 7.0, 1e-13);
}

// ---- the integrated contact --------------------------------------------------------------------

TEST(ObliqueImpactRk4, StickAtFirstTouchIsTheIntegrationsFirstPhase) {
  // Linear: tan(theta) <= mu k_n / k_t; Mindlin: tan(theta) <= mu (4/3) E* / (8 G*). 1 % either
  // side of the threshold the integration's first phase follows the closed form.
  for (const ObliqueContact& c :
       {linear_contact(), hertz_contact(), linear_contact(0.5), hertz_contact(0.5)}) {
    const double threshold =
        c.hertz ? c.mu * 4.0 / 3.0 * c.e_star / (8.0 * c.g_star) : c.mu * c.k_n / c.k_t;
    for (double f : {0.99, 1.01}) {
      const Incidence in{kSpeed, kSpeed * threshold * f};
      const bool predicted = sticks_at_first_touch(c, kSphere, wall(), in);
      EXPECT_EQ(predicted, f < 1.0) << name(c) << " " << f;
      EXPECT_EQ(integrate_oblique_impact(c, kSphere, wall(), in, kSteps).sticks_first, predicted)
          << name(c) << " " << f;
    }
  }
  // With pull a tangential dashpot's jump at first touch is taken up by the reset of xi at once:
  // the springs still decide.
  ObliqueContact damped = linear_contact(0.5);
  damped.tangential_damping = 50.0;
  for (double f : {0.99, 1.01}) {
    const Incidence in{kSpeed, kSpeed * damped.mu * damped.k_n / damped.k_t * f};
    EXPECT_EQ(sticks_at_first_touch(damped, kSphere, wall(), in), f < 1.0) << f;
    EXPECT_EQ(integrate_oblique_impact(damped, kSphere, wall(), in, kSteps).sticks_first, f < 1.0)
        << f;
  }
  // Clamped with a normal dashpot, F_b starts at eta_n v_n while the spring starts at zero: it
  // sticks at any angle unless a tangential dashpot outgrows it.
  ObliqueContact c = linear_contact(0.5, EndOfContact::Clamp);
  EXPECT_TRUE(sticks_at_first_touch(c, kSphere, wall(), at_angle(60.0)));
  EXPECT_TRUE(integrate_oblique_impact(c, kSphere, wall(), at_angle(60.0), kSteps).sticks_first);
  c.tangential_damping = 50.0; // eta_n = 2 zeta sqrt(m k_n) = 0.44 x 1317 = 580 N s/m
  const bool predicted = sticks_at_first_touch(c, kSphere, wall(), at_angle(60.0));
  EXPECT_FALSE(predicted); // 50 x 4.33 > 0.1 x 580 x 2.5
  EXPECT_EQ(integrate_oblique_impact(c, kSphere, wall(), at_angle(60.0), kSteps).sticks_first,
            predicted);
}

TEST(ObliqueImpactRk4, SlidingThroughoutIsTheRigidClosedForm) {
  // Sliding throughout, |P_t| = mu times the integral of F_b, which is the normal impulse: v_t'
  // is the rigid value exactly. The spin sees the lever r - delta/2 < r: between rigid
  // (1 - d_max/(2r)) and rigid. (Clamped with a normal dashpot the contact always sticks first,
  // F_b starting at eta_n v_n: not this case; the impulse test covers it.)
  for (const ObliqueContact& c :
       {linear_contact(), hertz_contact(), linear_contact(0.5), hertz_contact(0.5),
        linear_contact(1.0, EndOfContact::Clamp), hertz_contact(1.0, EndOfContact::Clamp)})
    for (double angle : {45.0, 60.0, 75.0, 85.0}) {
      const Incidence in = at_angle(angle);
      const ObliqueOutcome r = integrate_oblique_impact(c, kSphere, wall(), in, kSteps);
      EXPECT_NEAR(r.v_n / in.v_n, c.e_n, 1e-9) << name(c); // measured 4.0e-11
      const RigidOblique x = rigid_oblique_impact(kSphere, wall(), in, c.mu, c.e_n);
      ASSERT_TRUE(x.slides_throughout);
      EXPECT_NEAR(r.v_t, x.v_t, 1e-9 * in.v_t) << name(c) << " " << angle; // measured 4.0e-12
      EXPECT_NEAR(r.tangential_impulse, x.tangential_impulse,
                  1e-9 * std::abs(x.tangential_impulse)) // measured 2.7e-11
          << name(c) << " " << angle;
      EXPECT_LE(r.w1, x.w1 * (1.0 + 1e-12)) << name(c) << " " << angle;
      EXPECT_GE(r.w1, x.w1 * (1.0 - r.max_overlap / (2.0 * kR))) << name(c) << " " << angle;
      EXPECT_EQ(r.mode_changes, 1) << name(c) << " " << angle; // one switch, at first touch
      EXPECT_FALSE(r.sticks_first);
      EXPECT_DOUBLE_EQ(r.centre_angle, std::atan2(r.v_t, r.v_n));
      EXPECT_DOUBLE_EQ(r.contact_point_angle, std::atan2(r.v_t - kR * r.w1, r.v_n));
      EXPECT_DOUBLE_EQ(r.slip, r.v_t - kR * r.w1);
    }
}

TEST(ObliqueImpactRk4, HalvingTheStepShrinksTheDifferenceSixteenfold) {
  // RK4 with every stick/slip switch and end of contact located inside its step: fourth order.
  // Stick-slip angles (5, 10, 20 degrees), where nothing is in closed form. Measured ratios of
  // successive differences of v_t' and w' over 100 -> 200 -> 400 steps: 14.1 to 16.1.
  for (const ObliqueContact& c : {linear_contact(), hertz_contact(), linear_contact(0.5),
                                  hertz_contact(0.5, EndOfContact::Clamp)})
    for (double angle : {5.0, 10.0, 20.0}) {
      const Incidence in = at_angle(angle);
      const ObliqueOutcome a = integrate_oblique_impact(c, kSphere, wall(), in, 100);
      const ObliqueOutcome b = integrate_oblique_impact(c, kSphere, wall(), in, 200);
      const ObliqueOutcome f = integrate_oblique_impact(c, kSphere, wall(), in, 400);
      const double ratio_v = std::abs(a.v_t - b.v_t) / std::abs(b.v_t - f.v_t);
      const double ratio_w = std::abs(a.w1 - b.w1) / std::abs(b.w1 - f.w1);
      EXPECT_GT(ratio_v, 12.0) << name(c) << " " << angle;
      EXPECT_LT(ratio_v, 20.0) << name(c) << " " << angle;
      EXPECT_GT(ratio_w, 12.0) << name(c) << " " << angle;
      EXPECT_LT(ratio_w, 20.0) << name(c) << " " << angle;
      // And the finest run is converged far below what a verification case compares.
      EXPECT_LT(std::abs(b.v_t - f.v_t), 1e-7 * in.v_t) << name(c) << " " << angle; // 7.4e-9
    }
}

TEST(ObliqueImpactRk4, EnergyNeverGrowsWithAnElasticNormalLaw) {
  // e_n = 1, 1 ... 89 degrees: friction only takes energy away. The final kinetic energy is at
  // most the initial one (round-off: 1e-13 of it; measured, it falls by 8.6e-6 of it at least).
  // For the linear law the total energy
  // (kinetic + normal spring + 1/2 k_t xi^2) never exceeds its initial value either.
  for (const ObliqueContact& c :
       {linear_contact(), hertz_contact(), linear_contact(1.0, EndOfContact::Clamp),
        hertz_contact(1.0, EndOfContact::Clamp)})
    for (int angle = 1; angle <= 89; ++angle) {
      const ObliqueOutcome r =
          integrate_oblique_impact(c, kSphere, wall(), at_angle(angle), kSteps);
      EXPECT_LE(r.energy_out, r.energy_in * (1.0 + 1e-13)) << name(c) << " " << angle;
      EXPECT_LT(r.energy_out, r.energy_in) << name(c) << " " << angle; // friction did act
      if (!c.hertz) {
        EXPECT_LE(r.max_energy, r.energy_in * (1.0 + 1e-13)) << name(c) << " " << angle;
      }
    }
}

TEST(ObliqueImpactRk4, MindlinWithTheTotalDisplacementGainsEnergyWhileLoading) {
  // F_t = -k_t(delta) xi is not the gradient of 1/2 k_t(delta) xi^2 alone: while sticking,
  // d/dt (kinetic + normal + 1/2 k_t xi^2) = 1/2 (dk_t/dt) xi^2, > 0 while the contact loads.
  // At 5 degrees the total exceeds the incident energy by 1.1e-3 of it (measured) before the
  // unloading and the slip take it back; a law following the same convention will show it.
  const ObliqueOutcome r =
      integrate_oblique_impact(hertz_contact(), kSphere, wall(), at_angle(5.0), kSteps);
  EXPECT_GT(r.max_energy, r.energy_in * (1.0 + 5e-4));
  EXPECT_LT(r.energy_out, r.energy_in);
}

TEST(ObliqueImpactRk4, TangentialImpulseIsAtMostMuTimesTheNormalImpulseWithPull) {
  // With pull, F_b is the elastic part, whose impulse is the normal impulse m (1 + e) v_n (the
  // dashpot's integrates to zero between two zero overlaps): |P_t| <= mu (1 + e) m v_n at every
  // angle, with equality when sliding throughout (round-off and RK4: measured 2.7e-11 over it).
  // Bounding by |F_n| or max(F_n, 0) instead lets friction act on the pulling tail: at
  // e_n = 0.5, 60 degrees, 6.2 % and 2.9 % over (measured).
  for (ObliqueContact c : {linear_contact(0.5), hertz_contact(0.5)}) {
    for (double eta_t : {0.0, 20.0}) {
      c.tangential_damping = c.hertz ? eta_t * 1e2 : eta_t; // N s/m; Mindlin: x delta^(1/4)
      for (int angle = 1; angle <= 89; angle += 2) {
        const Incidence in = at_angle(angle);
        const ObliqueOutcome r = integrate_oblique_impact(c, kSphere, wall(), in, kSteps);
        const double limit = c.mu * (1.0 + c.e_n) * kMass * in.v_n;
        EXPECT_LE(std::abs(r.tangential_impulse), limit * (1.0 + 1e-9))
            << name(c) << " " << angle << " " << eta_t;
      }
    }
    c.tangential_damping = 0.0;
    // Clamped, F_b is the clamped force, whose impulse is the normal impulse m (1 + e_out) v_n
    // (e_out > e_n): the bound holds with it, and strictly, since the contact sticks first.
    ObliqueContact clamped = c;
    clamped.end = EndOfContact::Clamp;
    for (int angle = 1; angle <= 89; angle += 2) {
      const ObliqueOutcome r =
          integrate_oblique_impact(clamped, kSphere, wall(), at_angle(angle), kSteps);
      EXPECT_LT(std::abs(r.tangential_impulse), c.mu * r.normal_impulse) << name(c) << angle;
      EXPECT_GT(r.normal_impulse, (1.0 + c.e_n) * kMass * at_angle(angle).v_n) << angle;
    }
    const Incidence in = at_angle(60.0);
    const double limit = c.mu * (1.0 + c.e_n) * kMass * in.v_n;
    for (FrictionBound other : {FrictionBound::AbsoluteForce, FrictionBound::PositiveForce}) {
      c.bound = other;
      const ObliqueOutcome r = integrate_oblique_impact(c, kSphere, wall(), in, kSteps);
      EXPECT_GT(std::abs(r.tangential_impulse), 1.02 * limit) << name(c);
    }
  }
}

TEST(ObliqueImpactRk4, SmallAngleLimitOfTheLinearSpringIsTheStickingOscillator) {
  // Sticking, the slip is an undamped oscillator of frequency w_t = sqrt(kappa k_t / m*), so over
  // the contact time t_c it leaves v_s' / v_s = cos(w_t t_c) (derived in doc/physics.md section
  // 9). A short slip near the end (the bound falls to zero, the spring does not) and the lever
  // r - delta/2 move it by about -0.29 psi1 and -1.3 d_max / r (measured): at k_n = 1e13 N/m
  // (d_max / r = 2.6e-5) and mu = 0.5, psi1 = 1e-2, 1e-3, 1e-4 give 2.8e-3, 3.1e-4, 6.0e-5.
  for (double e_n : {1.0, 0.5}) {
    ObliqueContact c = linear_contact(e_n);
    c.k_n = 1e13;
    c.k_t = c.k_n * 2.0 * (1.0 - kNu) / (2.0 - kNu);
    c.mu = 0.5;
    const double zeta = -std::log(e_n) / std::sqrt(kPi * kPi + std::log(e_n) * std::log(e_n));
    const double t_c = kPi / (std::sqrt(c.k_n / kMass) * std::sqrt(1.0 - zeta * zeta));
    const double limit = std::cos(std::sqrt(3.5 * c.k_t / kMass) * t_c);
    double previous = 1.0;
    for (double psi1 : {1e-2, 1e-3, 1e-4}) {
      const double tan_theta = psi1 * c.mu * (1.0 + e_n) / 2.0;
      const Incidence in{kSpeed, kSpeed * tan_theta};
      const ObliqueOutcome r = integrate_oblique_impact(c, kSphere, wall(), in, kSteps);
      const double gap = std::abs(r.slip / in.v_t - limit);
      EXPECT_LT(gap, 0.4 * psi1 + 2.0 * r.max_overlap / kR) << e_n << " " << psi1;
      EXPECT_LT(gap, previous) << e_n << " " << psi1;
      previous = gap;
    }
  }
}

TEST(ObliqueImpactRk4, AHeavyLargePartnerSphereIsTheWall) {
  // m2 = m big^3, r2 = r big: every term of the partner falls as 1/big (R*, m*, its lever and
  // inertia). Largest difference measured (m/s, spin times r): Hertz 1.8e-7 at big = 1e3,
  // 1.8e-10 at 1e6; linear 1.6e-9, then none (1/m* rounds to 1/m).
  for (const ObliqueContact& c : {linear_contact(0.5), hertz_contact(0.5, EndOfContact::Clamp)}) {
    const Incidence in{kSpeed * std::cos(0.5), kSpeed * std::sin(0.5), 20.0, 0.0};
    const ObliqueOutcome w = integrate_oblique_impact(c, kSphere, wall(), in, kSteps);
    double previous = 1.0;
    for (double big : {1e3, 1e6}) {
      const Sphere partner{kMass * big * big * big, kR * big};
      const ObliqueOutcome p = integrate_oblique_impact(c, kSphere, partner, in, kSteps);
      const double gap =
          std::max({std::abs(p.v_t - w.v_t), std::abs(p.v_n - w.v_n), std::abs(p.w1 - w.w1) * kR});
      EXPECT_LT(gap, 1e-3 / big) << name(c) << " " << big;
      EXPECT_LE(gap, previous * 1e-2) << name(c) << " " << big;
      previous = gap;
      // The partner turns by -(r2 - delta/2) P_t / I2: -5 P_t / (2 m2 r2) within d_max / (2 r2).
      const double dw2 = -2.5 * p.tangential_impulse / (partner.mass * partner.radius);
      EXPECT_NEAR(p.w2, dw2, p.max_overlap / (2.0 * partner.radius) * std::abs(dw2))
          << name(c) << " " << big;
    }
  }
}

namespace {
// Hertz-Mindlin as vdem's scenes set it: Mindlin's dashpot 2 sqrt(5/6) |beta| sqrt(k_t m*) with
// k_t = 8 G* sqrt(R* delta), i.e. this coefficient times delta^(1/4) (contact/tangential.hpp).
ObliqueContact damped_mindlin(double e_n, const Sphere& s, double mu) {
  ObliqueContact c = hertz_contact(e_n);
  c.mu = mu;
  const double l = std::log(e_n);
  const double beta = 2.0 * std::sqrt(5.0 / 6.0) * std::abs(l) / std::sqrt(l * l + kPi * kPi);
  c.tangential_damping = beta * std::sqrt(8.0 * c.g_star * std::sqrt(s.radius) * s.mass);
  return c;
}
// psi2 and Omega of an impact on the wall (doc/physics.md section 13), with the realised e.
std::pair<double, double> normalised(const ObliqueOutcome& r, const Incidence& in, double mu,
                                     double radius) {
  const double scale = mu * (1.0 + r.v_n / in.v_n) * in.v_n;
  return {2.0 * r.slip / scale, 2.0 * radius * r.w1 / scale};
}
} // namespace

TEST(ObliqueImpactRk4, NormalisedReboundDependsNeitherOnSizeNorOnSpeedAtFixedRhoVSquared) {
  // delta_max / R = (15 pi rho v^2 / (12 E*))^(2/5) (with m = 4/3 pi rho R^3) does not depend on R,
  // and in units of delta_max and delta_max / v_n the Hertz-Mindlin equations hold only psi1, nu,
  // e and the levers' delta / R: a sphere 10 times larger, or 4 times denser and half as fast, at
  // the same psi1 has the same psi2 and Omega (doc/physics.md section 13). The dashpots scale with
  // sqrt(m*), as vdem sets them. Measured: 9e-14 at most, round-off: the scaled runs take the
  // same steps in scaled time, so even the integration's own error cancels.
  const double mu = 0.4, e = 0.5;
  for (double w0 : {2.0, 20.0, 84.0}) { // r w0 / v_n = 0.25, 2.5, 10.5: stick, micro-slip, slide
    const Sphere base{kMass, kR};
    const Incidence in0{0.2, 0.0, w0, 0.0};
    const ObliqueOutcome r0 =
        integrate_oblique_impact(damped_mindlin(e, base, mu), base, wall(), in0, 2 * kSteps);
    const auto [psi0, omega0] = normalised(r0, in0, mu, kR);
    // 10 times larger: the same v_n and the same psi1 (w0 10 times smaller).
    const Sphere large{kMass * 1e3, kR * 10.0};
    const Incidence in1{in0.v_n, 0.0, w0 / 10.0, 0.0};
    const ObliqueOutcome r1 =
        integrate_oblique_impact(damped_mindlin(e, large, mu), large, wall(), in1, 2 * kSteps);
    const auto [psi1, omega1] = normalised(r1, in1, mu, 10.0 * kR);
    // 4 times denser, half as fast (rho v^2 the same), the same psi1 (w0 halved).
    const Sphere dense{kMass * 4.0, kR};
    const Incidence in2{in0.v_n / 2.0, 0.0, w0 / 2.0, 0.0};
    const ObliqueOutcome r2 =
        integrate_oblique_impact(damped_mindlin(e, dense, mu), dense, wall(), in2, 2 * kSteps);
    const auto [psi2, omega2] = normalised(r2, in2, mu, kR);
    EXPECT_NEAR(psi1, psi0, 1e-11) << w0;
    EXPECT_NEAR(omega1, omega0, 1e-11) << w0;
    EXPECT_NEAR(psi2, psi0, 1e-11) << w0;
    EXPECT_NEAR(omega2, omega0, 1e-11) << w0;
    // And it does change with what it depends on: another e moves psi2 by far more.
    const ObliqueOutcome r3 =
        integrate_oblique_impact(damped_mindlin(0.9, base, mu), base, wall(), in0, 2 * kSteps);
    EXPECT_GT(std::abs(normalised(r3, in0, mu, kR).first - psi0), 1e-3) << w0;
  }
}

TEST(ObliqueImpactRk4, MindlinsDashpotInterruptsTheSlideEarlyInTheLoading) {
  // Far above rigid theory's sliding threshold (psi1 = -35: CHUNG_OOI_6's 21 rad/s), Mindlin's
  // dashpot, which grows as delta^(1/4) while the Coulomb bound grows as delta^(3/2), makes the
  // trial force fall back below the bound early in the loading: the contact sticks for a while
  // and the tangential impulse falls short of mu P_n (doc/physics.md section 13; measured here
  // 0.66 % short, 5 stick <-> slip switches). Without the tangential dashpot the same contact
  // slides throughout (one switch, to stick as the bound vanishes at separation) and
  // |P_t| = mu P_n (measured 1.7e-13 relative).
  const double mu = 0.4;
  const Sphere s{kMass, kR};
  const Incidence in{0.2, 0.0, 21.0 * 0.1 / kR, 0.0}; // r w0 = 2.1 m/s as CHUNG_OOI_6's
  ObliqueContact c = damped_mindlin(0.5, s, mu);
  const ObliqueOutcome damped = integrate_oblique_impact(c, s, wall(), in, 2 * kSteps);
  EXPECT_GT(damped.mode_changes, 1);
  EXPECT_LT(std::abs(damped.tangential_impulse), (1.0 - 2e-3) * mu * damped.normal_impulse);
  c.tangential_damping = 0.0;
  const ObliqueOutcome bare = integrate_oblique_impact(c, s, wall(), in, 2 * kSteps);
  EXPECT_NEAR(std::abs(bare.tangential_impulse), mu * bare.normal_impulse,
              1e-9 * mu * bare.normal_impulse);
}

TEST(ObliqueImpactRk4, UnequalSpheresSlidingThroughoutAreTheRigidClosedForm) {
  // Sphere 1 of 10 mm and 20 g onto sphere 2 of 30 mm and 0.2 kg, with spins: each sphere's
  // spin change, and the relative tangential velocity, as the rigid pair (kappa = 7/2).
  const Sphere a{0.02, 0.01}, b{0.2, 0.03};
  for (ObliqueContact c : {linear_contact(0.5), hertz_contact(0.5)}) {
    c.k_n = 1e6;
    c.k_t = 0.8 * c.k_n;
    const Incidence in{2.0, 3.0, 40.0, -10.0};
    const ObliqueOutcome r = integrate_oblique_impact(c, a, b, in, kSteps);
    const RigidOblique x = rigid_oblique_impact(a, b, in, c.mu, 0.5);
    ASSERT_TRUE(x.slides_throughout);
    EXPECT_NEAR(r.v_n, x.v_n, 1e-9 * in.v_n) << name(c);
    EXPECT_NEAR(r.v_t, x.v_t, 1e-9 * in.v_t) << name(c);
    // Spin changes: between rigid (1 - d_max / (2 r_i)) and rigid.
    const double dw1 = r.w1 - in.w1, dw2 = r.w2 - in.w2;
    EXPECT_LE(dw1, (x.w1 - in.w1) * (1.0 + 1e-12)) << name(c);
    EXPECT_GE(dw1, (x.w1 - in.w1) * (1.0 - r.max_overlap / (2.0 * a.radius))) << name(c);
    EXPECT_LE(dw2, (x.w2 - in.w2) * (1.0 + 1e-12)) << name(c);
    EXPECT_GE(dw2, (x.w2 - in.w2) * (1.0 - r.max_overlap / (2.0 * b.radius))) << name(c);
    // Momentum: the impulse on sphere 1 changes the relative velocity by P / m*.
    EXPECT_NEAR(r.tangential_impulse, effective_mass(a, b) * (r.v_t - in.v_t), 1e-15);
  }
}

TEST(ObliqueImpactRk4, CounterRotatingEqualSpheresFeelNoFriction) {
  // Chung and Ooi's test 7: v_t = 0 and w2 = -w1 keep the slip at zero at every overlap (the two
  // levers are equal), so the spins and the tangential velocity are unchanged to the last bit.
  const Sphere a{kMass, kR};
  for (const ObliqueContact& c : {linear_contact(0.5), hertz_contact(0.5)}) {
    const ObliqueOutcome r = integrate_oblique_impact(c, a, a, {kSpeed, 0.0, 7.0, -7.0}, kSteps);
    EXPECT_EQ(r.v_t, 0.0);
    EXPECT_EQ(r.w1, 7.0);
    EXPECT_EQ(r.w2, -7.0);
    EXPECT_EQ(r.mode_changes, 0);
  }
}

TEST(ObliqueImpactRk4, ForceDisplacementHistoryOfThorntonsFiveDegreeImpact) {
  // The history behind Thornton et al.'s loop: F_t against the integral of v_s. It must keep
  // |F_t| <= mu F_b at every sample, move xi with the displacement while sticking, and end with
  // both forces at zero.
  for (const ObliqueContact& c : {linear_contact(), hertz_contact()}) {
    std::vector<ContactSample> h;
    const ObliqueOutcome r =
        integrate_oblique_impact(c, kSphere, wall(), at_angle(5.0), kSteps, &h);
    ASSERT_GT(h.size(), 100u);
    int stick = 0, slip = 0;
    for (std::size_t i = 0; i < h.size(); ++i) {
      EXPECT_LE(std::abs(h[i].tangential_force), h[i].bound * (1.0 + 1e-12) + 1e-12) << i;
      (h[i].sticking ? stick : slip) += 1;
      if (i > 0 && h[i].sticking && h[i - 1].sticking) {
        EXPECT_NEAR(h[i].spring - h[i - 1].spring, h[i].displacement - h[i - 1].displacement,
                    1e-12 * std::abs(h.back().displacement))
            << i;
      }
    }
    EXPECT_GT(stick, 10) << name(c);
    EXPECT_GT(slip, 10) << name(c);
    EXPECT_GE(r.mode_changes, 1) << name(c);
    double max_bound = 0.0;
    for (const ContactSample& x : h)
      max_bound = std::max(max_bound, x.bound);
    EXPECT_LT(h.back().bound, 1e-9 * max_bound) << name(c); // the overlap is back to zero
    // The tangential impulse is the integral of the sampled force (trapezoid, to 1e-4).
    double impulse = 0.0;
    for (std::size_t i = 1; i < h.size(); ++i)
      impulse +=
          0.5 * (h[i].tangential_force + h[i - 1].tangential_force) * (h[i].time - h[i - 1].time);
    EXPECT_NEAR(impulse, r.tangential_impulse, 1e-4 * std::abs(r.tangential_impulse)) << name(c);
  }
}

TEST(ObliqueImpactRk4, RefusesWhatItCannotIntegrate) {
  const Incidence in = at_angle(30.0);
  ObliqueContact c = linear_contact();
  c.k_t = 0.0;
  EXPECT_THROW(integrate_oblique_impact(c, kSphere, wall(), in, kSteps), std::invalid_argument);
  EXPECT_THROW(integrate_oblique_impact(linear_contact(0.0), kSphere, wall(), in, kSteps),
               std::invalid_argument);
  EXPECT_THROW(integrate_oblique_impact(linear_contact(), kSphere, wall(), {-1.0, 1.0}, kSteps),
               std::invalid_argument);
  EXPECT_THROW(integrate_oblique_impact(linear_contact(), kSphere,
                                        {std::numeric_limits<double>::infinity(), 1.0}, in, kSteps),
               std::invalid_argument); // half a wall
  EXPECT_THROW(integrate_oblique_impact(linear_contact(), wall(), kSphere, in, kSteps),
               std::invalid_argument);
}

TEST(ObliqueImpactRk4, UnequalPairConvergesAtFourthOrderToo) {
  // The pair's extra state (the partner's spin and lever) keeps the order: measured ratio 15.5
  // for v_t', w1' and w2' alike (all three change with P_t).
  const Sphere a{0.02, 0.01}, b{0.2, 0.03};
  for (ObliqueContact c : {linear_contact(0.5), hertz_contact(0.5)}) {
    c.k_n = 1e6;
    c.k_t = 0.8 * c.k_n;
    const Incidence in{2.0, 0.2, 10.0, -4.0};
    const ObliqueOutcome x = integrate_oblique_impact(c, a, b, in, 100);
    const ObliqueOutcome y = integrate_oblique_impact(c, a, b, in, 200);
    const ObliqueOutcome z = integrate_oblique_impact(c, a, b, in, 400);
    EXPECT_GE(z.mode_changes, 1) << name(c); // linear: sticks, then slips; Mindlin: slides first
    for (double ratio : {std::abs(x.v_t - y.v_t) / std::abs(y.v_t - z.v_t),
                         std::abs(x.w1 - y.w1) / std::abs(y.w1 - z.w1),
                         std::abs(x.w2 - y.w2) / std::abs(y.w2 - z.w2)}) {
      EXPECT_GT(ratio, 12.0) << name(c);
      EXPECT_LT(ratio, 20.0) << name(c);
    }
  }
}

// ---- slip then roll, rolling resistance --------------------------------------------------------

TEST(SlipRoll, MfixDem04ByHand) {
  // d = 1 mm, u0 = 0.1 m/s, no spin, g = 9.81: t_s = 2 u0 / (7 mu g), then u = 5 u0 / 7.
  for (double mu : {0.2, 0.4, 0.6, 0.8, 1.0}) {
    const SlipRoll s{0.1, 0.0, mu, 9.81, 0.0005};
    EXPECT_DOUBLE_EQ(s.slip_time(), 2.0 * 0.1 / (7.0 * mu * 9.81));
    EXPECT_NEAR(s.rolling_velocity(), 0.5 / 7.0, 1e-16);
    EXPECT_NEAR(s.spin(1.0), 0.5 / 7.0 / 0.0005, 1e-12);
    EXPECT_NEAR(s.velocity(0.5 * s.slip_time()), 0.1 - 0.5 * mu * 9.81 * s.slip_time(), 1e-16);
    EXPECT_DOUBLE_EQ(s.velocity(10.0), s.rolling_velocity()); // it then rolls on
  }
  EXPECT_NEAR(SlipRoll({0.1, 0.0, 0.2, 9.81, 0.0005}).slip_time(), 0.01456240, 1e-8);
  // Backspin of 100 rad/s on r = 1 mm: slip 0.2 m/s, then (5 u0 + 2 r w0) / 7 = 0.3/7 m/s; a
  // topspin from rest drives the sphere forward to 2 r w0 / 7.
  const SlipRoll back{0.1, -100.0, 0.5, 9.81, 0.001};
  EXPECT_NEAR(back.rolling_velocity(), (5.0 * 0.1 - 2.0 * 0.001 * 100.0) / 7.0, 1e-16);
  const SlipRoll top{0.0, 100.0, 0.5, 9.81, 0.001};
  EXPECT_NEAR(top.rolling_velocity(), 2.0 * 0.1 / 7.0, 1e-16);
  EXPECT_GT(top.velocity(0.5 * top.slip_time()), 0.0);
}

TEST(SlipRoll, AngularMomentumAboutTheContactPointIsConserved) {
  // Friction acts at the contact point and gravity and the normal force through the centre
  // (about that point they cancel), so m a u + I w is the same at every time, in both phases,
  // and the rolling end state has u = a w. Checked with a lever a = r and a < r.
  for (double lever : {0.0, 0.0009})
    for (double w0 : {-300.0, 0.0, 50.0, 400.0}) {
      const SlipRoll s{0.1, w0, 0.3, 9.81, 0.001, lever};
      const double inertia = 0.4 * 0.001 * 0.001; // per unit mass
      const double a = s.arm();
      const double l0 = a * s.u0 + inertia * s.w0;
      for (double f : {0.0, 0.3, 0.999, 1.0, 2.0}) {
        const double t = f * s.slip_time();
        EXPECT_NEAR(a * s.velocity(t) + inertia * s.spin(t), l0, 1e-15) << lever << " " << w0;
      }
      EXPECT_NEAR(s.rolling_velocity(), a * s.spin(s.slip_time()), 1e-13) << lever << " " << w0;
    }
}

TEST(RollingResistance, ClosedFormsByHand) {
  // Spinning in place, no friction: w0 = 10 rad/s, mu_r = 0.05, g = 9.81, r = 2.5 mm:
  // rate 5/2 x 0.05 x 9.81 / 0.0025 = 490.5 rad/s^2, stops at 20.39 ms.
  EXPECT_NEAR(spin_without_friction(10.0, 0.05, 9.81, 0.0025, 0.01), 10.0 - 4.905, 1e-12);
  EXPECT_DOUBLE_EQ(spin_without_friction(10.0, 0.05, 9.81, 0.0025, 1.0), 0.0);
  EXPECT_NEAR(spin_without_friction(-10.0, 0.05, 9.81, 0.0025, 0.01), -10.0 + 4.905, 1e-12);
  // Rolling with friction: 5/7 mu_r g = 0.35036 m/s^2.
  EXPECT_NEAR(rolling_velocity_with_resistance(1.0, 0.05, 9.81, 1.0), 1.0 - 0.05 * 9.81 * 5.0 / 7.0,
              1e-15);
  EXPECT_DOUBLE_EQ(rolling_velocity_with_resistance(1.0, 0.05, 9.81, 10.0), 0.0);
}

TEST(RollingResistance, InclineRegimes) {
  const double g = 9.81, r = 0.01;
  // Without rolling resistance: rolls up to tan(theta) = 7/2 mu with 5/7 g sin(theta).
  const double mu = 0.2, edge = std::atan(3.5 * mu);
  const Incline roll = incline_motion(edge - 1e-9, mu, 0.0, g, r);
  EXPECT_EQ(roll.motion, InclineMotion::Rolls);
  EXPECT_NEAR(roll.acceleration, 5.0 / 7.0 * g * std::sin(edge), 1e-8);
  EXPECT_NEAR(roll.angular_acceleration, roll.acceleration / r, 1e-6);
  const Incline slide = incline_motion(edge + 1e-9, mu, 0.0, g, r);
  EXPECT_EQ(slide.motion, InclineMotion::Slides);
  EXPECT_NEAR(slide.acceleration, g * (std::sin(edge) - mu * std::cos(edge)), 1e-8);
  // The two regimes meet continuously at the edge, with rolling resistance too (the edge is
  // tan(theta) = (7 mu - 5 mu_r) / 2); a wrong edge would leave a jump.
  for (double mu_r : {0.0, 0.02, 0.1}) {
    const double t = std::atan((7.0 * mu - 5.0 * mu_r) / 2.0);
    const Incline below = incline_motion(t - 1e-9, mu, mu_r, g, r);
    const Incline above = incline_motion(t + 1e-9, mu, mu_r, g, r);
    EXPECT_EQ(below.motion, InclineMotion::Rolls) << mu_r;
    EXPECT_EQ(above.motion, InclineMotion::Slides) << mu_r;
    EXPECT_NEAR(below.acceleration, above.acceleration, 1e-7) << mu_r;
    EXPECT_NEAR(below.angular_acceleration, above.angular_acceleration, 1e-5) << mu_r;
  }
  // At rest up to tan(theta) = mu_r; just above it rolls off with a = 5/7 g (sin - mu_r cos).
  const double mu_r = 0.1, rest = std::atan(mu_r);
  EXPECT_EQ(incline_motion(rest - 1e-9, mu, mu_r, g, r).motion, InclineMotion::AtRest);
  const Incline off = incline_motion(deg(10.0), mu, mu_r, g, r);
  EXPECT_EQ(off.motion, InclineMotion::Rolls);
  EXPECT_NEAR(off.acceleration, 5.0 / 7.0 * g * (std::sin(deg(10.0)) - mu_r * std::cos(deg(10.0))),
              1e-15);
  // Friction weaker than the slope with a strong rolling torque: slides without turning.
  const Incline skid = incline_motion(deg(20.0), 0.1, 0.5, g, r);
  EXPECT_EQ(skid.motion, InclineMotion::Slides);
  EXPECT_EQ(skid.angular_acceleration, 0.0);
}

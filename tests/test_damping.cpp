#include "contact/linear_spring_dashpot.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

using namespace vdem;

// Damping from restitution and its inverse must round-trip for any mass and stiffness.
class DampingRoundTrip : public ::testing::TestWithParam<double> {};

TEST_P(DampingRoundTrip, RestitutionFromDampingInvertsIt) {
  const double e = GetParam();
  for (double m : {1e-6, 0.5, 10.9}) {
    for (double k : {1e3, 5e4, 5e9}) {
      const double eta = damping_from_restitution(e, m, k);
      EXPECT_NEAR(restitution_from_damping(eta, m, k), e, 1e-13) << "m=" << m << " k=" << k;
    }
  }
}

INSTANTIATE_TEST_SUITE_P(Restitutions, DampingRoundTrip,
                         ::testing::Values(0.01, 0.1, 0.5, 0.7, 0.9, 0.999));

TEST(Damping, ElasticContactHasNoDashpot) {
  EXPECT_EQ(damping_from_restitution(1.0, 2.0, 1e5), 0.0);
}

TEST(Damping, MatchesTheClosedFormAtOneValue) {
  // eta = 2 sqrt(m k) |ln e| / sqrt(pi^2 + ln^2 e), evaluated by hand for e = 0.5, m = 2, k = 8.
  const double l = std::log(0.5);
  const double expected = 2.0 * 4.0 * -l / std::sqrt(std::numbers::pi * std::numbers::pi + l * l);
  EXPECT_DOUBLE_EQ(damping_from_restitution(0.5, 2.0, 8.0), expected);
}

TEST(Damping, CollisionTimeOfUndampedContactIsHalfThePeriod) {
  EXPECT_DOUBLE_EQ(collision_time(4.0, 0.0, 1.0), std::numbers::pi / 2.0);
}

TEST(LinearSpringDashpot, PullsAtTheEndOfContactUnlessClamped) {
  const auto pull = LinearSpringDashpot::from_restitution(1e5, 0.5, EndOfContact::Pull);
  const auto clamp = LinearSpringDashpot::from_restitution(1e5, 0.5, EndOfContact::Clamp);
  // Tiny overlap, separating fast: spring ~0, dashpot pulls.
  const double f = pull.force(1e-9, -1.0, 2.0);
  EXPECT_LT(f, 0.0);
  EXPECT_NEAR(f, 1e5 * 1e-9 - pull.eta(2.0), 1e-12);
  EXPECT_EQ(clamp.force(1e-9, -1.0, 2.0), 0.0);
  // Approaching: both repel identically.
  EXPECT_DOUBLE_EQ(pull.force(1e-3, 0.5, 2.0), clamp.force(1e-3, 0.5, 2.0));
  EXPECT_DOUBLE_EQ(pull.eta(2.0), damping_from_restitution(0.5, 2.0, 1e5));
}

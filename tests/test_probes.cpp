// The probes on trajectories built by hand: the apex of a sampled parabola is its vertex (flight
// rule) or the larger sample at the sign change of v_z (MFIX's rule); a contact's start and end
// are interpolated where the overlap crosses zero, and the restitution is the ratio of the normal
// speeds after and before.
#include "probes/apex_probe.hpp"
#include "probes/contact_probe.hpp"

#include <gtest/gtest.h>

using namespace vdem;

namespace {

// One particle of radius 0.1 m at height z with vertical velocity vz, touching or not.
Particles one(double z, double vz, bool touching, double fz = 0.0) {
  Particles p;
  p.add(Vec3(0, 0, z), Vec3(0, 0, vz), 0.1, 1000.0, 0, 0);
  p.contacts[0] = touching ? 1 : 0;
  p.force[0] = Vec3(0, 0, fz);
  return p;
}

// A free flight from z0 = 0.1 m at v0 = 1 m/s with g = 10 m/s^2: vertex 0.1 + 1/20 = 0.15 m at
// t = 0.1 s. Sampled every 0.03 s, no sample falls on the vertex: the samples at 0.09 and
// 0.12 s are 0.1495 and 0.148 m.
constexpr double kZ0 = 0.1, kV0 = 1.0, kG = 10.0, kDt = 0.03;
double z_at(double t) {
  return kZ0 + kV0 * t - 0.5 * kG * t * t;
}
double v_at(double t) {
  return kV0 - kG * t;
}

} // namespace

TEST(ApexProbe, FlightRuleGivesTheVertexOfTheSampledParabola) {
  ApexProbe probe(0, Vec3::UnitZ(), ApexProbe::Rule::Flight, 5);
  probe.observe(one(kZ0, kV0, true)); // leaving the floor
  for (int k = 1; k <= 6; ++k)
    probe.observe(one(z_at(k * kDt), v_at(k * kDt), false));
  ASSERT_EQ(probe.apex_heights().size(), 1u);
  EXPECT_NEAR(probe.apex_heights()[0], 0.15, 1e-14);
  // Not the highest sample (0.1495 m), half a millimetre lower.
  EXPECT_GT(probe.apex_heights()[0] - 0.1495, 4e-4);
}

TEST(ApexProbe, FlightRuleIgnoresSignChangesWhileTouching) {
  // An oscillation on the spring is no bounce: no flight, no apex.
  ApexProbe probe(0, Vec3::UnitZ(), ApexProbe::Rule::Flight, 5);
  for (int k = 0; k <= 6; ++k)
    probe.observe(one(z_at(k * kDt), v_at(k * kDt), true));
  EXPECT_TRUE(probe.apex_heights().empty());
}

TEST(ApexProbe, MfixRuleTakesTheLargerSampleAtTheSignChangeEvenInContact) {
  ApexProbe probe(0, Vec3::UnitZ(), ApexProbe::Rule::VelocitySignChange, 5);
  for (int k = 0; k <= 6; ++k) // touching throughout: the rule does not look at contacts
    probe.observe(one(z_at(k * kDt), v_at(k * kDt), true));
  // v_z changes sign between t = 0.09 (v = +0.1) and 0.12 s (v = -0.2): max(0.1495, 0.148).
  ASSERT_EQ(probe.apex_heights().size(), 1u);
  EXPECT_NEAR(probe.apex_heights()[0], z_at(0.09), 1e-15);
  EXPECT_NEAR(probe.apex_heights()[0], 0.1495, 1e-15);
}

TEST(ApexProbe, StopsAtItsNumberOfBounces) {
  ApexProbe probe(0, Vec3::UnitZ(), ApexProbe::Rule::VelocitySignChange, 2);
  for (int bounce = 0; bounce < 4; ++bounce)
    for (int k = 0; k <= 6; ++k)
      probe.observe(one(z_at(k * kDt), v_at(k * kDt), false));
  EXPECT_TRUE(probe.done());
  EXPECT_EQ(probe.apex_heights().size(), 2u);
}

TEST(ContactProbe, WallContactStartEndOverlapForceAndRestitution) {
  // Radius 0.1 m over the plane z = 0. Overlaps (0.1 - z) at t = 0, 0.01, ..., 0.05 s:
  // -0.02, -0.01, +0.005, +0.008, +0.003, -0.004. Start: between 0.01 and 0.02 s at
  // 0.01 + 0.01 (0.01 / 0.015) = 0.0166667 s; end: between 0.04 and 0.05 s at
  // 0.04 + 0.01 (0.003 / 0.007) = 0.0442857 s. Approach speed 1 m/s (the sample before the
  // contact), rebound 0.8 m/s (the sample after it): restitution 0.8.
  ContactProbe probe = ContactProbe::wall(0, PlaneWall{Vec3::Zero(), Vec3::UnitZ(), "floor"});
  const double z[] = {0.12, 0.11, 0.095, 0.092, 0.097, 0.104};
  const double vz[] = {-1.0, -1.0, -0.5, 0.0, 0.6, 0.8};
  const double fz[] = {999.0, 999.0, 30.0, 50.0, 20.0, 999.0}; // outside the contact: ignored
  for (int k = 0; k < 6; ++k) {
    EXPECT_FALSE(probe.finished());
    probe.observe(0.01 * k, one(z[k], vz[k], false, fz[k]));
  }
  ASSERT_TRUE(probe.finished());
  EXPECT_NEAR(probe.contact_time(), (0.04 + 0.03 / 7.0) - (0.01 + 0.01 / 1.5), 1e-15);
  EXPECT_NEAR(probe.max_overlap(), 0.008, 1e-15);
  EXPECT_DOUBLE_EQ(probe.max_force(), 50.0);
  EXPECT_DOUBLE_EQ(probe.speed_in(), 1.0);
  EXPECT_DOUBLE_EQ(probe.speed_out(), 0.8);
  EXPECT_DOUBLE_EQ(probe.restitution(), 0.8);
}

TEST(ContactProbe, PairRestitutionFromTheRelativeNormalVelocity) {
  // Spheres of radius 0.1 m on the x axis, 0 moving +1 and 1 moving -1 m/s (approach 2 m/s);
  // afterwards -0.45 and +0.45 m/s (separation 0.9 m/s): restitution 0.45. Gaps between the
  // surfaces at t = 0, 1, 2, 3 ms: +0.01, -0.01 (overlap), -0.005, +0.002.
  ContactProbe probe = ContactProbe::pair(1, 0);
  const double gap[] = {0.01, -0.01, -0.005, 0.002};
  const double v0[] = {1.0, 0.2, -0.3, -0.45};
  for (int k = 0; k < 4; ++k) {
    Particles p;
    p.add(Vec3(0, 0, 0), Vec3(v0[k], 0, 0), 0.1, 1000.0, 0, 0);
    p.add(Vec3(0.2 + gap[k], 0, 0), Vec3(-v0[k], 0, 0), 0.1, 1000.0, 0, 1);
    probe.observe(1e-3 * k, p);
  }
  ASSERT_TRUE(probe.finished());
  EXPECT_DOUBLE_EQ(probe.speed_in(), 2.0);
  EXPECT_DOUBLE_EQ(probe.speed_out(), 0.9);
  EXPECT_NEAR(probe.restitution(), 0.45, 1e-15);
  // Start half-way between 0 and 1 ms; end at 2 + 0.005 / 0.007 ms.
  EXPECT_NEAR(probe.contact_time(), (2e-3 + 1e-3 * 5.0 / 7.0) - 0.5e-3, 1e-15);
  EXPECT_NEAR(probe.max_overlap(), 0.01, 1e-15);
}

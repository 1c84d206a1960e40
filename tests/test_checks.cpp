// A check's verdict comes from its measured value and limit through one function, and a NaN on
// either side fails every kind of check.
#include "harness/case.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>

using namespace vdem::verification;

namespace {
const double kNaN = std::numeric_limits<double>::quiet_NaN();
const double kInf = std::numeric_limits<double>::infinity();
} // namespace

TEST(Check, AtMost) {
  EXPECT_TRUE(at_most("x", 0.5, 1.0).passed());
  EXPECT_TRUE(at_most("x", 1.0, 1.0).passed()); // the limit itself passes
  EXPECT_FALSE(at_most("x", 1.0000001, 1.0).passed());
  EXPECT_FALSE(at_most("x", kInf, 1.0).passed());
  const Check c = at_most("what", 2.0, 3.0, "note");
  EXPECT_EQ(c.what(), "what");
  EXPECT_EQ(c.measured(), 2.0);
  EXPECT_EQ(c.limit(), 3.0);
  EXPECT_EQ(c.note(), "note");
  EXPECT_STREQ(c.relation(), "<=");
}

TEST(Check, AtLeastAndBelow) {
  EXPECT_TRUE(at_least("x", 2.0, 1.0).passed());
  EXPECT_TRUE(at_least("x", 1.0, 1.0).passed());
  EXPECT_FALSE(at_least("x", 0.5, 1.0).passed());
  EXPECT_TRUE(below("x", 0.999, 1.0).passed());
  EXPECT_FALSE(below("x", 1.0, 1.0).passed()); // strictly below
}

TEST(Check, WithinMeasuresTheDistanceFromTheReference) {
  const Check c = within("x", 1.25, 1.0, 0.3);
  EXPECT_TRUE(c.passed());
  EXPECT_DOUBLE_EQ(c.measured(), 0.25);
  EXPECT_TRUE(within("x", 0.75, 1.0, 0.3).passed()); // either side
  EXPECT_FALSE(within("x", 1.5, 1.0, 0.3).passed());
  EXPECT_FALSE(within("x", 0.5, 1.0, 0.3).passed());
}

TEST(Check, IsTrueRecordsTheFactAsOneOrZero) {
  EXPECT_TRUE(is_true("x", true).passed());
  EXPECT_EQ(is_true("x", true).measured(), 1.0);
  EXPECT_FALSE(is_true("x", false).passed());
  EXPECT_EQ(is_true("x", false).measured(), 0.0);
  EXPECT_EQ(is_true("x", false).limit(), 1.0);
}

TEST(Check, NaNFailsEveryCheck) {
  EXPECT_FALSE(at_most("x", kNaN, 1.0).passed());
  EXPECT_FALSE(at_most("x", 0.0, kNaN).passed());
  EXPECT_FALSE(at_least("x", kNaN, 1.0).passed());
  EXPECT_FALSE(at_least("x", 2.0, kNaN).passed());
  EXPECT_FALSE(below("x", kNaN, 1.0).passed());
  EXPECT_FALSE(below("x", 0.0, kNaN).passed());
  EXPECT_FALSE(within("x", kNaN, 1.0, 10.0).passed());
  EXPECT_FALSE(within("x", 1.0, kNaN, 10.0).passed());
  EXPECT_FALSE(within("x", 1.0, 1.0, kNaN).passed());
  EXPECT_FALSE(within("x", kInf, kInf, 1.0).passed()); // inf - inf is NaN
}

TEST(Check, OneFailedCheckFailsThePoint) {
  PointResult r;
  r.checks.push_back(at_most("a", 0.0, 1.0));
  EXPECT_TRUE(r.passed());
  r.checks.push_back(at_most("b", kNaN, 1.0));
  EXPECT_FALSE(r.passed());
  SweepResult s;
  s.points.push_back(PointResult{});
  s.points[0].checks.push_back(is_true("c", true));
  EXPECT_TRUE(s.passed());
  s.sweep_checks.push_back(below("d", 1.0, 1.0));
  EXPECT_FALSE(s.passed());
}

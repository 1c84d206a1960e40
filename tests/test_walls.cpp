#include "walls/plane.hpp"

#include <gtest/gtest.h>

using namespace vdem;

TEST(PlaneWall, OverlapIsRadiusMinusSignedDistance) {
  const PlaneWall floor{Vec3(0, 0, 0), Vec3::UnitZ(), "floor"};
  EXPECT_DOUBLE_EQ(floor.signed_distance(Vec3(3, -2, 0.25)), 0.25);
  EXPECT_DOUBLE_EQ(floor.overlap(Vec3(3, -2, 0.25), 0.3), 0.05);
  EXPECT_LT(floor.overlap(Vec3(0, 0, 1.0), 0.3), 0.0);             // clear of the wall
  EXPECT_DOUBLE_EQ(floor.signed_distance(Vec3(0, 0, -0.1)), -0.1); // behind it
}

TEST(PlaneWall, TiltedPlaneMeasuresAlongItsNormal) {
  const Vec3 n = Vec3(1, 1, 0).normalized();
  const PlaneWall w{Vec3(1, 0, 0), n, "tilted"};
  // The point (1, 1, 5) lies 1/sqrt(2) from the plane x + y = 1.
  EXPECT_NEAR(w.signed_distance(Vec3(1, 1, 5)), 1.0 / std::sqrt(2.0), 1e-15);
  EXPECT_NEAR(w.overlap(Vec3(1, 1, 5), 1.0), 1.0 - 1.0 / std::sqrt(2.0), 1e-15);
}

TEST(Box, SixInwardPlanesContainTheInterior) {
  const Vec3 lo(0, -1, 2), hi(1, 1, 4);
  const auto box = make_box(lo, hi);
  const Vec3 centre = 0.5 * (lo + hi);
  for (const PlaneWall& w : box) {
    EXPECT_NEAR(w.normal.norm(), 1.0, 1e-15);
    EXPECT_GT(w.signed_distance(centre), 0.0) << w.name;
  }
  // Distances from the centre to the six faces are the half extents.
  EXPECT_DOUBLE_EQ(box[0].signed_distance(centre), 0.5);
  EXPECT_DOUBLE_EQ(box[3].signed_distance(centre), 1.0);
  EXPECT_DOUBLE_EQ(box[5].signed_distance(centre), 1.0);
  // A point just outside the top face is behind exactly that face.
  const Vec3 above(0.5, 0.0, 4.1);
  for (const PlaneWall& w : box)
    EXPECT_EQ(w.signed_distance(above) < 0.0, w.name == "z_max") << w.name;
}

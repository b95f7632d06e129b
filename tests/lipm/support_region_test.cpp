// Support-region geometry: sole rectangles, the hull of two soles, signed distances.
#include <gtest/gtest.h>

#include "core/geometry/support_region.hpp"

namespace pedilab {
namespace {

const SoleGeometry kSole{0.096, 0.069};

TEST(SupportRegion, SoleSignedDistance) {
  const auto sole = SupportRegion::sole({0.1, -0.047}, kSole);
  EXPECT_EQ(sole.vertex_count(), 4);
  EXPECT_NEAR(sole.signed_distance({0.1, -0.047}), 0.0345, 1e-15);  // half the width
  EXPECT_NEAR(sole.signed_distance({0.1 + 0.048 + 0.01, -0.047}), -0.01, 1e-15);
  EXPECT_NEAR(sole.signed_distance({0.1 + 0.048 + 0.003, -0.047 + 0.0345 + 0.004}), -0.005, 1e-15);
  EXPECT_TRUE(sole.contains({0.14, -0.02}));
  EXPECT_FALSE(sole.contains({0.0, 0.0}));
}

TEST(SupportRegion, HullOfSideBySideSolesIsTheirBoundingRectangle) {
  const auto hull = SupportRegion::hull_of_soles({0.0, 0.047}, {0.0, -0.047}, kSole);
  EXPECT_EQ(hull.vertex_count(), 4);
  EXPECT_NEAR(hull.signed_distance({0.0, 0.0}), 0.048, 1e-15);  // nearest: the toe and heel edges
  EXPECT_NEAR(hull.signed_distance({0.0, 0.047 + 0.0345 + 0.002}), -0.002, 1e-15);
}

TEST(SupportRegion, HullOfStaggeredSolesCoversTheGapDiagonally) {
  const auto hull = SupportRegion::hull_of_soles({0.0, 0.047}, {0.1, -0.047}, kSole);
  EXPECT_EQ(hull.vertex_count(), 6);
  EXPECT_TRUE(hull.contains({0.05, 0.0}));
  // The corner (-0.048, -0.0815) lies outside: the hull's lower-left edge cuts it off.
  EXPECT_FALSE(hull.contains({-0.048, -0.0815}));
  for (int i = 0; i < hull.vertex_count(); ++i) {
    EXPECT_NEAR(hull.signed_distance(hull.vertex(i)), 0.0, 1e-15);
  }
}

TEST(SupportRegion, SoleRangePerAxis) {
  const Range x = sole_range(0.1, kSole, 0);
  const Range y = sole_range(-0.047, kSole, 1);
  EXPECT_DOUBLE_EQ(x.lower, 0.052);
  EXPECT_DOUBLE_EQ(x.upper, 0.148);
  EXPECT_DOUBLE_EQ(y.upper - y.lower, 0.069);
}

}  // namespace
}  // namespace pedilab

// Support-region geometry: sole rectangles, the hull of two soles, signed distances.
#include <gtest/gtest.h>

#include <algorithm>

#include <Eigen/Geometry>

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

namespace pedilab {
namespace {

constexpr double kPi = 3.14159265358979323846;

TEST(TurnedSole, ItsCornersAreTheSolesRotatedAboutItsCentre) {
  const Eigen::Vector2d centre(0.2, 0.1);
  const double yaw = 0.3;
  const SupportRegion turned = SupportRegion::sole(centre, kSole, yaw);
  const SupportRegion level = SupportRegion::sole(Eigen::Vector2d::Zero(), kSole);
  ASSERT_EQ(turned.vertex_count(), 4);
  const Eigen::Rotation2Dd rotation(yaw);
  for (int i = 0; i < 4; ++i) EXPECT_LT((turned.vertex(i) - (centre + rotation * level.vertex(i))).norm(), 1e-15) << i;
  // A point on the foot's own x axis, 1 cm beyond the toe, is 1 cm outside.
  EXPECT_NEAR(turned.signed_distance(centre + rotation * Eigen::Vector2d(0.048 + 0.01, 0.0)), -0.01, 1e-15);
  // A quarter turn is the transposed sole.
  const SupportRegion quarter = SupportRegion::sole(centre, kSole, 0.5 * kPi);
  EXPECT_NEAR(quarter.signed_distance(centre + Eigen::Vector2d(0.0, 0.048)), 0.0, 1e-15);
  EXPECT_NEAR(quarter.signed_distance(centre + Eigen::Vector2d(0.0345, 0.0)), 0.0, 1e-15);
}

TEST(TurnedSole, ItsPerAxisRangeIsABoxInsideIt) {
  // Of yaw 0 the sole's own extent; turned, every corner of the box inside the turned sole, the
  // box touching it (the largest of its proportions); at a quarter turn the transposed sole.
  EXPECT_DOUBLE_EQ(sole_range(0.1, kSole, 0).upper, 0.1 + 0.048);
  EXPECT_DOUBLE_EQ(sole_range(0.1, kSole, 1, 0.0).lower, 0.1 - 0.0345);
  for (double yaw : {0.05, 0.2, 0.5, 0.8, 1.2, 0.5 * kPi, 2.5, -0.7}) {
    const Eigen::Vector2d centre(0.3, -0.2);
    const Range x = sole_range(centre.x(), kSole, 0, yaw), y = sole_range(centre.y(), kSole, 1, yaw);
    const SupportRegion turned = SupportRegion::sole(centre, kSole, yaw);
    double least = 1.0;
    for (double cx : {x.lower, x.upper}) {
      for (double cy : {y.lower, y.upper}) least = std::min(least, turned.signed_distance({cx, cy}));
    }
    EXPECT_GE(least, -1e-15) << yaw;
    EXPECT_LE(least, 1e-12) << yaw;  // a corner on the edge: the box is as large as it can be
    EXPECT_NEAR(x.lower + x.upper, 2.0 * centre.x(), 1e-15);
  }
  const Range quarter = sole_range(0.0, kSole, 0, 0.5 * kPi);
  EXPECT_NEAR(quarter.upper, 0.0345, 1e-12);
}

TEST(TurnedSole, TurnedBoxesAndTheirHullHoldTheTurnedCorners) {
  const SupportRegion box = SupportRegion::turned_box({1.0, 0.0}, 0.5 * kPi, {-0.01, -0.02}, {0.03, 0.02});
  EXPECT_TRUE(box.contains({1.0, 0.029}));   // the frame's x is the world's y
  EXPECT_FALSE(box.contains({1.0, -0.011}));
  const SupportRegion hull =
      SupportRegion::hull_of_turned_boxes({0.0, 0.05}, 0.2, {-0.04, -0.03}, {0.05, 0.03}, {0.0, -0.05}, -0.2,
                                          {-0.04, -0.03}, {0.05, 0.03});
  EXPECT_TRUE(hull.contains({0.0, 0.0}));
  EXPECT_TRUE(hull.contains(Eigen::Vector2d(0.0, 0.05) + Eigen::Rotation2Dd(0.2) * Eigen::Vector2d(0.049, 0.029)));
  EXPECT_FALSE(hull.contains(Eigen::Vector2d(0.0, 0.05) + Eigen::Rotation2Dd(0.2) * Eigen::Vector2d(0.051, 0.0)));
}

}  // namespace
}  // namespace pedilab

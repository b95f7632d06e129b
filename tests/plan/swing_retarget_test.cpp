// A swing retargeted in flight (SwingMotion::retarget): continuous to the acceleration where it is
// retargeted, landing at rest on the new target at T, its height and yaw as planned; before
// lift-off only the target changes; an untouched swing is the planned profile. Retimed (a new
// touchdown): continuous in height and yaw as well, at rest on the floor at the new touchdown, never
// below it; the same touchdown is the plain retarget to the bit; a touchdown past T is not taken.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include <Eigen/Core>

#include "core/planning/interval_plan.hpp"
#include "tests/plan/right_swing.hpp"

namespace pedilab {
namespace {

// The horizontal acceleration by central differences of the velocity.
Eigen::Vector2d acceleration(const SwingMotion& s, double t, double h = 1e-6) {
  return (s.velocity(t + h).head<2>() - s.velocity(t - h).head<2>()) / (2.0 * h);
}

TEST(SwingRetarget, IsContinuousToTheAccelerationWhereItIsRetargeted) {
  const SwingMotion planned = test::right_swing();
  SwingMotion moved = planned;
  const double t = 0.27;
  moved.retarget(t, {0.21, -0.09});
  EXPECT_LT((moved.position(t) - planned.position(t)).norm(), 1e-15);
  EXPECT_LT((moved.velocity(t) - planned.velocity(t)).norm(), 1e-14);
  // Just after t (differences inside the retargeted part): the accelerations differ by the jerk's
  // step times 2 us, where a jump would be of the order of the planned 2 m/s^2.
  EXPECT_LT((acceleration(moved, t + 2e-6) - acceleration(planned, t + 2e-6)).norm(), 2e-3);
  // Before the retarget the path is the planned one.
  EXPECT_EQ(moved.position(0.2), planned.position(0.2));
}

TEST(SwingRetarget, LandsAtRestOnTheNewTargetWithItsHeightAndYawAsPlanned) {
  const SwingMotion planned = test::right_swing();
  SwingMotion moved = planned;
  moved.retarget(0.3, {0.21, -0.09});
  EXPECT_LT((moved.position(0.5) - Eigen::Vector3d(0.21, -0.09, 0.0)).norm(), 1e-15);
  EXPECT_LT((moved.position(0.5 - 1e-9) - Eigen::Vector3d(0.21, -0.09, 0.0)).norm(), 1e-9);
  EXPECT_LT(moved.velocity(0.5).head<2>().norm(), 1e-12);
  EXPECT_LT(acceleration(moved, 0.5 - 1e-5).norm(), 0.02);  // the jerk times 10 us; a planned one is 2 m/s^2
  for (double t : {0.32, 0.4, 0.45}) {
    EXPECT_DOUBLE_EQ(moved.position(t).z(), planned.position(t).z());
    EXPECT_DOUBLE_EQ(moved.velocity(t).z(), planned.velocity(t).z());
    EXPECT_DOUBLE_EQ(moved.yaw(t), planned.yaw(t));
  }
}

TEST(SwingRetarget, RetargetsComposeFromThePathInForce) {
  SwingMotion moved = test::right_swing();
  moved.retarget(0.2, {0.18, -0.06});
  const SwingMotion once = moved;
  moved.retarget(0.35, {0.16, -0.08});
  EXPECT_LT((moved.position(0.35) - once.position(0.35)).norm(), 1e-15);
  EXPECT_LT((moved.velocity(0.35) - once.velocity(0.35)).norm(), 1e-13);
  EXPECT_LT((moved.position(0.5).head<2>() - Eigen::Vector2d(0.16, -0.08)).norm(), 1e-15);
  // Before the latest retarget: the planned profile to the first target (what was driven before 0.2 s).
  EXPECT_EQ(moved.position(0.15), test::right_swing().position(0.15));
}

TEST(SwingRetarget, BeforeLiftOffOnlyTheTargetChanges) {
  const SwingMotion planned = test::right_swing();
  SwingMotion moved = planned;
  moved.retarget(0.05, {0.2, -0.05});
  EXPECT_FALSE(moved.retargeted);
  EXPECT_EQ(moved.position(0.05), planned.start);
  // The planned profile to the new target: half way at the swing's middle.
  EXPECT_NEAR(moved.position(0.3).x(), 0.15, 1e-15);
}

// The height's and the yaw's velocity by central differences.
Eigen::Vector2d height_and_yaw_rate(const SwingMotion& s, double t, double h = 1e-7) {
  return {(s.position(t + h).z() - s.position(t - h).z()) / (2.0 * h), (s.yaw(t + h) - s.yaw(t - h)) / (2.0 * h)};
}

SwingMotion turning_right_swing() {
  SwingMotion s = test::right_swing();
  s.target_yaw = 0.3;
  return s;
}

TEST(SwingRetime, IsContinuousInHeightAndYawAndLandsAtRestOnTheFloorAtTheNewTouchdown) {
  const SwingMotion planned = turning_right_swing();
  SwingMotion moved = planned;
  const double t = 0.22, touchdown = 0.34;
  moved.retarget(t, {0.21, -0.09}, touchdown);
  ASSERT_TRUE(moved.retimed);
  EXPECT_DOUBLE_EQ(moved.lands_at(), touchdown);
  EXPECT_LT((moved.position(t) - planned.position(t)).norm(), 1e-15);
  EXPECT_LT((moved.velocity(t) - planned.velocity(t)).norm(), 1e-14);
  EXPECT_NEAR(moved.yaw(t), planned.yaw(t), 1e-15);
  // Differentiated just after t: the height's and yaw's rates as planned (no step in velocity).
  EXPECT_LT((height_and_yaw_rate(moved, t + 1e-6) - height_and_yaw_rate(planned, t + 1e-6)).norm(), 1e-3);
  // Landed at the new touchdown, at rest, on the target with its heading; airborne until then.
  EXPECT_TRUE(moved.airborne(touchdown - 1e-3));
  EXPECT_FALSE(moved.airborne(touchdown));
  EXPECT_LT((moved.position(touchdown - 1e-9) - Eigen::Vector3d(0.21, -0.09, 0.0)).norm(), 1e-8);
  EXPECT_EQ(moved.position(0.4), Eigen::Vector3d(0.21, -0.09, 0.0));
  EXPECT_LT(moved.velocity(touchdown).norm(), 1e-12);
  EXPECT_NEAR(moved.yaw(touchdown - 1e-9), 0.3, 1e-8);
  EXPECT_EQ(moved.yaw(0.45), 0.3);
  // Never below the floor on the way down (a short descent's quintic would dip under it).
  for (double s = t; s < touchdown; s += 1e-3) EXPECT_GE(moved.position(s).z(), 0.0) << s;
}

TEST(SwingRetime, TheSameTouchdownIsThePlainRetargetToTheBit) {
  SwingMotion plain = test::right_swing(), timed = test::right_swing();
  plain.retarget(0.27, {0.21, -0.09});
  timed.retarget(0.27, {0.21, -0.09}, 0.5);
  EXPECT_FALSE(timed.retimed);
  for (double t : {0.3, 0.41, 0.49}) {
    EXPECT_EQ(plain.position(t), timed.position(t));
    EXPECT_EQ(plain.velocity(t), timed.velocity(t));
  }
}

TEST(SwingRetime, ATouchdownPastTOrBeforeLiftOffIsNotTaken) {
  SwingMotion late = test::right_swing();
  late.retarget(0.3, {0.2, -0.05}, 0.6);
  EXPECT_FALSE(late.retimed);
  EXPECT_DOUBLE_EQ(late.lands_at(), 0.5);
  SwingMotion standing = test::right_swing();
  standing.retarget(0.05, {0.2, -0.05}, 0.35);
  EXPECT_FALSE(standing.retimed) << "before lift-off the timing stands";
  EXPECT_EQ(standing.target.head<2>(), Eigen::Vector2d(0.2, -0.05));
}

TEST(SwingRetime, ALaterRetimeComposesFromThePathInForceAndMayLengthenBackToT) {
  SwingMotion moved = test::right_swing();
  moved.retarget(0.2, {0.18, -0.06}, 0.3);
  const SwingMotion once = moved;
  moved.retarget(0.25, {0.17, -0.07}, 0.45);
  EXPECT_LT((moved.position(0.25) - once.position(0.25)).norm(), 1e-15);
  EXPECT_LT((moved.velocity(0.25) - once.velocity(0.25)).norm(), 1e-13);
  EXPECT_DOUBLE_EQ(moved.lands_at(), 0.45);
  EXPECT_LT((moved.position(0.45 - 1e-9) - Eigen::Vector3d(0.17, -0.07, 0.0)).norm(), 1e-8);
}

TEST(SwingRetarget, AnUntouchedSwingIsThePlannedProfile) {
  // Eq. (27)-(28) evaluated directly: the retarget's machinery leaves the planned swing to the bit.
  const SwingMotion s = test::right_swing();
  const double t = 0.23;
  const double u = (t - s.lift_off) / (s.duration - s.lift_off);
  const double profile = u - std::sin(2.0 * std::numbers::pi * u) / (2.0 * std::numbers::pi);
  const Eigen::Vector3d expected = s.start + (s.target - s.start) * profile;
  EXPECT_EQ(s.position(t).head<2>(), expected.head<2>());
}

}  // namespace
}  // namespace pedilab

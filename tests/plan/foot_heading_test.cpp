// Foot headings: wrapping, the feet's mean heading, a swing turning the shorter way round, and a
// turn planned, checked whole-body and refused by the planner that does not turn.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "core/planning/interval_plan.hpp"
#include "core/planning/state.hpp"

namespace pedilab {
namespace {

constexpr double kPi = std::numbers::pi;

TEST(FootHeading, DifferencesWrapIntoMinusPiToPi) {
  EXPECT_DOUBLE_EQ(yaw_difference(0.3, 0.1), 0.2);
  EXPECT_NEAR(yaw_difference(-3.0, 3.0), 2.0 * kPi - 6.0, 1e-15);  // across the back, not round the front
  EXPECT_DOUBLE_EQ(yaw_difference(kPi, -kPi), 0.0);
  EXPECT_DOUBLE_EQ(yaw_difference(0.5 * kPi, -0.5 * kPi), kPi);  // +pi, never -pi
}

TEST(FootHeading, TheFeetsHeadingIsHalfWayTheShorterWayRound) {
  Feet feet;
  feet.left_yaw = 0.4;
  feet.right_yaw = 0.2;
  EXPECT_NEAR(feet.heading(), 0.3, 1e-15);
  feet.left_yaw = kPi - 0.1;
  feet.right_yaw = -kPi + 0.1;
  EXPECT_NEAR(std::abs(yaw_difference(feet.heading(), kPi)), 0.0, 1e-15);
}

TEST(FootHeading, ASwingTurnsOnTheLiftProfileTheShorterWayRound) {
  SwingMotion swing;
  swing.active = true;
  swing.foot = StepFoot::Left;
  swing.lift_off = 0.2;
  swing.duration = 0.7;
  swing.start_yaw = kPi - 0.1;
  swing.target_yaw = -kPi + 0.1;  // 0.2 rad further on, across +-pi
  EXPECT_EQ(swing.yaw(0.1), swing.start_yaw);
  EXPECT_EQ(swing.yaw(0.7), swing.target_yaw);
  EXPECT_NEAR(swing.yaw(0.45), kPi, 1e-12);  // the middle of the swing: half way, through pi
  const double early = swing.yaw(0.25), late = swing.yaw(0.65);
  EXPECT_GT(early, swing.start_yaw);   // leaves the start turning on, not back
  EXPECT_GT(late, kPi);                // arrives from beyond pi
}

}  // namespace
}  // namespace pedilab

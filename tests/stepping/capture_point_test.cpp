// capture-point's geometry (core/stepping/capture_point_stepping.hpp): a known capture-point
// offset moves the step by exactly that (times the gain), clipped at the no-crossing limit (sole
// width + gap from the stance foot, laterally) and at the straight-legged reach 2 sqrt(l^2 - h^2).
#include <gtest/gtest.h>

#include <cmath>

#include "core/stepping/capture_point_stepping.hpp"
#include "tests/stepping/ut_mu2_step.hpp"

namespace pedilab {
namespace {

constexpr double kSoleWidth = test::kUtMu2SoleWidth;
constexpr double kLegReach = test::kUtMu2LegReach;
constexpr double kHeight = test::kUtMu2ComHeight;
const double kOmega = std::sqrt(9.80665 / kHeight);

SteppingSettings settings() { return test::ut_mu2_stepping_settings(); }
SteppingInput right_step(const Eigen::Vector2d& offset) { return test::ut_mu2_right_step(offset); }

struct Moved {
  StepCommand out;
  SteppingSignals signals;
  bool moved = false;
};

Moved adjust(const SteppingInput& in, const CapturePointOptions& options = {}) {
  const CapturePointStepping layer(settings(), options);
  Moved m;
  m.moved = layer.adjust(in, m.out, m.signals);
  return m;
}

TEST(CapturePointStepping, TheReachRuleOnUtMu2) {
  EXPECT_NEAR(step_reach(kLegReach, kHeight), 2.0 * std::sqrt(0.311 * 0.311 - 0.29 * 0.29), 1e-15);
  EXPECT_NEAR(step_reach(kLegReach, kHeight), 0.2247, 1e-4);
  EXPECT_EQ(step_reach(0.3, 0.3), 0.0);
}

TEST(CapturePointStepping, AKnownOffsetMovesTheStepByExactlyThat) {
  const Eigen::Vector2d offset(0.012, -0.008);  // forward and outward (right): within every limit
  const Moved m = adjust(right_step(offset));
  EXPECT_TRUE(m.moved);
  EXPECT_FALSE(m.signals.clipped);
  EXPECT_NEAR(m.signals.capture_point_offset.x(), offset.x(), 1e-15);
  EXPECT_NEAR(m.signals.capture_point_offset.y(), offset.y(), 1e-15);
  EXPECT_NEAR(m.out.target.x(), 0.10 + offset.x(), 1e-15);
  EXPECT_NEAR(m.out.target.y(), -0.047 + offset.y(), 1e-15);
  EXPECT_EQ(m.out.target.z(), 0.0);
}

TEST(CapturePointStepping, ThePositionOffsetCountsAsTheVelocityOne) {
  SteppingInput in = right_step(Eigen::Vector2d::Zero());
  in.measured.position.x() += 0.01;          // 1 cm ahead
  in.measured.velocity.x() = -0.004 * kOmega;  // moving back: the capture point 6 mm ahead
  const Moved m = adjust(in);
  EXPECT_NEAR(m.out.target.x(), 0.10 + 0.006, 1e-12);
  EXPECT_NEAR(m.out.target.y(), -0.047, 1e-15);
}

TEST(CapturePointStepping, TheGainScalesTheOffset) {
  const Moved m = adjust(right_step({0.01, -0.005}), {.gain = 2.0});
  EXPECT_NEAR(m.out.target.x(), 0.12, 1e-15);
  EXPECT_NEAR(m.out.target.y(), -0.057, 1e-15);
  const Moved off = adjust(right_step({0.01, -0.005}), {.gain = 0.0});
  EXPECT_FALSE(off.moved);
}

// Inward (toward the stance foot): clipped where the soles' inner edges are min_gap apart.
TEST(CapturePointStepping, NoCrossingClipsAnInwardStepAtTheSoleWidthPlusTheGap) {
  const Moved m = adjust(right_step({0.0, 0.06}));  // wants y = 0.013: across the stance foot's sole
  EXPECT_TRUE(m.signals.clipped);
  EXPECT_NEAR(0.047 - m.out.target.y(), kSoleWidth + 0.01, 1e-15);
  EXPECT_NEAR(m.out.target.x(), 0.10, 1e-15) << "the forward part is within reach: kept";
  const Moved wide_gap = adjust(right_step({0.0, 0.06}), {.min_gap = 0.03});
  EXPECT_NEAR(0.047 - wide_gap.out.target.y(), kSoleWidth + 0.03, 1e-15);
}

// A robot that walks no narrower than its narrowest stance (robot.yaml): the clip is there instead.
TEST(CapturePointStepping, NoCrossingKeepsTheRobotsNarrowestStance) {
  SteppingSettings s = settings();
  s.narrowest_stance = 0.09;
  const CapturePointStepping layer(s, CapturePointOptions{});
  StepCommand out;
  SteppingSignals signals;
  EXPECT_TRUE(layer.adjust(right_step({0.0, 0.06}), out, signals));
  EXPECT_TRUE(signals.clipped);
  EXPECT_NEAR(0.047 - out.target.y(), 0.09 + 0.01, 1e-15);
}

// Far outward, then far forward: clipped to the reach circle about the stance foot.
TEST(CapturePointStepping, TheReachClipsTheLateralThenTheForwardDistance) {
  const double reach = step_reach(kLegReach, kHeight);
  const Moved out = adjust(right_step({0.0, -0.5}));
  EXPECT_TRUE(out.signals.clipped);
  EXPECT_NEAR(0.047 - out.out.target.y(), reach, 1e-15);
  EXPECT_NEAR(out.out.target.x(), 0.05, 1e-12) << "at full lateral reach no forward distance is left";
  const Moved ahead = adjust(right_step({0.5, 0.0}));
  EXPECT_TRUE(ahead.signals.clipped);
  const double lateral = 0.047 - ahead.out.target.y();
  EXPECT_NEAR(lateral, 0.094, 1e-15) << "the commanded width is within its limits";
  EXPECT_NEAR(ahead.out.target.x() - 0.05, std::sqrt(reach * reach - lateral * lateral), 1e-15);
  const Moved back = adjust(right_step({-0.5, 0.0}));
  EXPECT_NEAR(back.out.target.x() - 0.05, -std::sqrt(reach * reach - lateral * lateral), 1e-15);
  const Moved half = adjust(right_step({0.5, 0.0}), {.reach_share = 0.5});
  EXPECT_NEAR(half.out.target.x() - 0.05, std::sqrt(0.25 * reach * reach - lateral * lateral), 1e-15);
}

TEST(CapturePointStepping, ALeftStepIsLimitedOnItsOwnSide) {
  SteppingInput in = right_step(Eigen::Vector2d::Zero());
  in.commanded.foot = StepFoot::Left;
  in.commanded.target = {0.10, 0.047, 0.0};
  in.feet.left = {0.0, 0.047, 0.0};
  in.feet.right = {0.05, -0.047, 0.0};
  in.measured.velocity.y() = -0.1 * kOmega;  // the capture point 10 cm to the right: across the right foot
  const Moved m = adjust(in);
  EXPECT_NEAR(m.out.target.y() - (-0.047), kSoleWidth + 0.01, 1e-15);
}

TEST(CapturePointStepping, StayCommandsAreNotMoved) {
  SteppingInput in = right_step({0.05, 0.05});
  in.commanded.foot = StepFoot::Stay;
  in.commanded.target = {0.05, 0.0, 0.0};
  const Moved m = adjust(in);
  EXPECT_FALSE(m.moved);
  EXPECT_EQ(m.out.target, in.commanded.target);
  EXPECT_EQ(m.signals.capture_point_offset, Eigen::Vector2d::Zero());
}

TEST(CapturePointStepping, OptionsOutOfRangeAreRefusedByKey) {
  const auto schema = capture_point_options_schema();
  OptionValues bad;
  bad.set("gain", -1.0);
  try {
    schema.descriptors().resolve(bad);
    FAIL() << "gain -1 accepted";
  } catch (const OptionError& e) {
    EXPECT_EQ(e.key(), "gain");
  }
  OptionValues zero;
  zero.set("reach_share", 0.0);
  EXPECT_THROW(schema.descriptors().resolve(zero), OptionError);
}

}  // namespace
}  // namespace pedilab

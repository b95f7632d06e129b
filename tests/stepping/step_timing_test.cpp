// step-timing's answer (core/stepping/step_timing_stepping.hpp) on a right step of UT-mu2: on the
// plan nothing moves; an offset whose growth the stance sole's room absorbs (ankle_share of its
// half-extents) moves nothing either, the same offset moves the step when that room is 0 (the
// paper's CoP held at the sole's centre); beyond the room the step goes with the offset, outward
// or forward, and sooner.
#include <gtest/gtest.h>

#include <cmath>

#include "core/stepping/step_timing_stepping.hpp"

namespace pedilab {
namespace {

constexpr double kHeight = 0.29;
const double kOmega = std::sqrt(9.80665 / kHeight);

SteppingSettings settings() {
  SteppingSettings s;
  s.sole = {0.096172, 0.069172};  // UT-mu2's
  s.leg_reach = 0.311;
  return s;
}

// A right step of 5 cm from the left foot at (0.05, 0.047), T 0.5 s, the plan at rest over the
// feet; the measured capture point `offset` from the plan's (by the COM's velocity alone).
SteppingInput right_step(const Eigen::Vector2d& offset) {
  SteppingInput in;
  in.commanded.foot = StepFoot::Right;
  in.commanded.target = {0.10, -0.047, 0.0};
  in.commanded.T = 0.5;
  in.nominal.position = {0.05, 0.0, kHeight};
  in.measured = in.nominal;
  in.measured.velocity.head<2>() = offset * kOmega;
  in.feet.left = {0.05, 0.047, 0.0};
  in.feet.right = {0.0, -0.047, 0.0};
  return in;
}

struct Answer {
  StepCommand out;
  bool moved = false;
};

Answer adjust(const Eigen::Vector2d& offset, const StepTimingOptions& options = {}) {
  const StepTimingStepping layer(settings(), options);
  const SteppingInput in = right_step(offset);
  Answer a;
  SteppingSignals signals;
  a.moved = layer.adjust(in, a.out, signals);
  EXPECT_NEAR((signals.capture_point_offset - offset).norm(), 0.0, 1e-15);
  return a;
}

TEST(StepTiming, OnThePlanTheCommandStandsToTheBit) {
  const Answer a = adjust(Eigen::Vector2d::Zero());
  EXPECT_FALSE(a.moved);
  EXPECT_EQ(a.out.target, right_step(Eigen::Vector2d::Zero()).commanded.target);
  EXPECT_EQ(a.out.T, 0.5);
}

// Growth e^(omega T) = 18.3; the lateral room, the sole's half-width 34.6 mm, absorbs (18.3 - 1) x
// 34.6 mm = 0.60 m of touchdown DCM error: a 20 mm boundary offset (0.37 m grown) is the ZMP's.
TEST(StepTiming, AnOffsetTheSolesRoomAbsorbsMovesNothingButMovesThePapersCopAtTheCentre) {
  const Eigen::Vector2d offset(0.0, -0.020);
  EXPECT_FALSE(adjust(offset).moved);
  const Answer paper = adjust(offset, {.ankle_share = 0.0});
  EXPECT_TRUE(paper.moved);
  EXPECT_LT(paper.out.target.y(), -0.047) << "outward, with the offset";
}

TEST(StepTiming, BeyondTheRoomTheStepGoesWithTheOffsetAndGrowsWithIt) {
  const Answer side = adjust({0.0, -0.045});
  const Answer more = adjust({0.0, -0.055});
  ASSERT_TRUE(side.moved);
  EXPECT_LT(side.out.target.y(), -0.047);
  EXPECT_LT(more.out.target.y(), side.out.target.y());
  // Sooner too: the DCM diverges for less time; it has travelled less far forward by then, so the
  // landing comes back.
  EXPECT_LT(side.out.T, 0.5);
  EXPECT_LT(side.out.target.x(), 0.10);

  const Answer ahead = adjust({0.080, 0.0});
  ASSERT_TRUE(ahead.moved);
  EXPECT_GT(ahead.out.target.x(), 0.10) << "forward, with the offset";
  EXPECT_LT(ahead.out.T, 0.5) << "a DCM running ahead steps sooner";
  EXPECT_GE(ahead.out.T, StepTimingOptions{}.min_duration_share * 0.5 - 1e-12);
}

}  // namespace
}  // namespace pedilab

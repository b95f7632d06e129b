// step-timing's answer (core/stepping/step_timing_stepping.hpp) on a right step of UT-mu2: on the
// plan nothing moves; an offset whose growth the stance sole's room absorbs (ankle_share of its
// half-extents) moves nothing either, the same offset moves the step when that room is 0 (the
// paper's CoP held at the sole's centre); beyond the room the step goes with the offset, outward
// or forward, and sooner. In flight (in_swing, elapsed > 0): on the plan nothing moves, an offset
// ahead lands the step sooner and farther, and no step is lengthened past its T.
#include <gtest/gtest.h>


#include "core/stepping/step_timing_stepping.hpp"
#include "tests/stepping/ut_mu2_step.hpp"

namespace pedilab {
namespace {

SteppingSettings settings() { return test::ut_mu2_stepping_settings(); }
SteppingInput right_step(const Eigen::Vector2d& offset) { return test::ut_mu2_right_step(offset); }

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

Answer adjust_in_flight(const Eigen::Vector2d& offset, double elapsed) {
  const StepTimingStepping layer(settings(), {.in_swing = true});
  EXPECT_TRUE(layer.retargets_in_swing());
  SteppingInput in = right_step(offset);
  in.elapsed = elapsed;
  Answer a;
  SteppingSignals signals;
  a.moved = layer.adjust(in, a.out, signals);
  return a;
}

TEST(StepTimingInFlight, OnThePlanNothingMoves) {
  const Answer a = adjust_in_flight(Eigen::Vector2d::Zero(), 0.3);
  EXPECT_FALSE(a.moved);
  EXPECT_EQ(a.out.T, 0.5);
}

TEST(StepTimingInFlight, AnOffsetAheadLandsTheStepSoonerAndFartherNeverLater) {
  const Answer ahead = adjust_in_flight({0.080, 0.0}, 0.2);
  ASSERT_TRUE(ahead.moved);
  EXPECT_GT(ahead.out.target.x(), 0.10);
  EXPECT_LT(ahead.out.T, 0.5);
  EXPECT_GE(ahead.out.T, StepTimingOptions{}.min_duration_share * 0.5 - 1e-12);
  // With 0.3 s left the sole's ZMP has less time to answer: 43 mm ahead, which it absorbs from the
  // boundary (below 48 mm (1 - e^{-omega T}) = 45 mm), moves the step in flight (above 40 mm).
  EXPECT_FALSE(adjust({0.043, 0.0}).moved);
  EXPECT_TRUE(adjust_in_flight({0.043, 0.0}, 0.2).moved);
  // Whatever the offset, in flight a step lands by its T (the interval's COM plan ends there).
  for (const Eigen::Vector2d& offset : {Eigen::Vector2d(-0.08, 0.0), Eigen::Vector2d(0.0, 0.06), Eigen::Vector2d(0.0, -0.08)}) {
    EXPECT_LE(adjust_in_flight(offset, 0.2).out.T, 0.5) << offset.transpose();
  }
}

}  // namespace
}  // namespace pedilab

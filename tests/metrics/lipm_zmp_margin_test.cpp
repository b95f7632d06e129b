// The planned ZMP's margin on the closed forms: trajectories whose ZMP crosses the support
// boundary for a known time and depth (a line, a parabola, a dip narrower than the grid, a region
// that switches at lift-off), against the analytic values.
#include <gtest/gtest.h>

#include <cmath>
#include <stdexcept>
#include <vector>

#include "core/metrics/lipm_zmp_margin.hpp"
#include "tests/metrics/hand_plans.hpp"

namespace pedilab {
namespace {

using test::hand_interval;
using test::hand_step;
using test::kHandSole;
using test::zmp_piece;

// x(t) = 0.05 + d - k (t - tm)^2 as a polynomial in t: outside the front edge x = 0.05 for
// |t - tm| < r = sqrt(d / k), by d - k s^2: time 2 r, integral 4/3 d r.
LipmPiece parabola(double d, double k, double tm) {
  return zmp_piece(0.0, {0.05 + d - k * tm * tm, 2.0 * k * tm, -k, 0.0});
}

TEST(LipmZmpMargin, ALineThroughTheFrontEdge) {
  // x = 0.03 + 0.04 t on [0, 1]: outside from t = 0.5, depth 0.04 (t - 0.5).
  const std::vector<IntervalPlan> plans{hand_interval(1.0, zmp_piece(0.0, {0.03, 0.04, 0, 0}), zmp_piece(0.0, {}))};
  const MarginFigures m = measure_lipm_margin(plans, kHandSole);
  EXPECT_NEAR(m.violation_time, 0.5, 1e-12);
  EXPECT_NEAR(m.violation_integral, 0.04 * 0.5 * 0.5 / 2.0, 1e-15);
  EXPECT_NEAR(m.min, -0.02, 1e-15);
  EXPECT_NEAR(m.min_time, 1.0, 1e-12);
  // The margin is min(0.05 - x, 0.08) inside: 0.02 - 0.04 t, uniform in time from 0.02 to -0.02.
  EXPECT_NEAR(m.p5, -0.02 + 0.05 * 0.04, 1e-6);
}

TEST(LipmZmpMargin, AParabolaOutsideForAKnownTimeAndDepth) {
  const double d = 0.004, k = 0.1, tm = 0.5, r = std::sqrt(d / k);
  const std::vector<IntervalPlan> plans{hand_interval(1.0, parabola(d, k, tm), zmp_piece(0.0, {0.01, 0, 0, 0}))};
  const MarginFigures m = measure_lipm_margin(plans, kHandSole);
  EXPECT_NEAR(m.violation_time, 2.0 * r, 1e-12);
  EXPECT_NEAR(m.violation_integral, 4.0 / 3.0 * d * r, 1e-15);
  EXPECT_NEAR(m.min, -d, 1e-12);
  EXPECT_NEAR(m.min_time, tm, 1e-5);  // golden section: the minimum's place to sqrt(precision)
}

TEST(LipmZmpMargin, ADipNarrowerThanTheGridIsFound) {
  // 20 ms outside, by at most 10 um, centred off the 50 ms grid: no grid point is outside, the
  // refinement of the grid's local minimum finds it.
  const double d = 1e-5, k = 0.1, tm = 0.5123, r = std::sqrt(d / k);
  const std::vector<IntervalPlan> plans{hand_interval(1.0, parabola(d, k, tm), zmp_piece(0.0, {}))};
  const MarginFigures m = measure_lipm_margin(plans, kHandSole, 0.05);
  EXPECT_NEAR(m.violation_time, 2.0 * r, 1e-12);
  EXPECT_NEAR(m.violation_integral, 4.0 / 3.0 * d * r, 1e-16);
  EXPECT_NEAR(m.min, -d, 1e-12);
}

TEST(LipmZmpMargin, SeveralIntervalsAndPiecesAddUp) {
  // Two intervals of the line case; the second one in two pieces split at 0.25 s: the same
  // figures twice.
  IntervalPlan split = hand_interval(1.0, zmp_piece(0.0, {0.03, 0.04, 0, 0}), zmp_piece(0.0, {}));
  split.axes[0].trajectory.add_piece(zmp_piece(0.25, {0.04, 0.04, 0, 0}));
  const std::vector<IntervalPlan> plans{hand_interval(1.0, zmp_piece(0.0, {0.03, 0.04, 0, 0}), zmp_piece(0.0, {})),
                                        split};
  const MarginFigures m = measure_lipm_margin(plans, kHandSole);
  EXPECT_NEAR(m.violation_time, 1.0, 1e-12);
  EXPECT_NEAR(m.violation_integral, 2.0 * 0.005, 1e-15);
  EXPECT_NEAR(m.min, -0.02, 1e-15);
}

TEST(LipmZmpMargin, TheRegionShrinksToTheSupportSoleAtLiftOff) {
  // The ZMP rests at the origin, between the soles: inside the hull until Ts = 0.3, then 0.02 m
  // outside the right (support) sole, y in [-0.08, -0.02], for the remaining 0.7 s.
  const std::vector<IntervalPlan> plans{hand_step(1.0, 0.3, zmp_piece(0.0, {}), zmp_piece(0.0, {}))};
  const MarginFigures m = measure_lipm_margin(plans, kHandSole);
  EXPECT_NEAR(m.violation_time, 0.7, 1e-12);
  EXPECT_NEAR(m.violation_integral, 0.7 * 0.02, 1e-15);
  EXPECT_NEAR(m.min, -0.02, 1e-15);
  EXPECT_NEAR(m.p5, -0.02, 1e-9);
  // Lifting at 0: the support sole alone from the start.
  const std::vector<IntervalPlan> at_kick{hand_step(1.0, 0.0, zmp_piece(0.0, {}), zmp_piece(0.0, {}))};
  EXPECT_NEAR(measure_lipm_margin(at_kick, kHandSole).violation_time, 1.0, 1e-12);
}

TEST(LipmZmpMargin, APieceBoundaryARoundingErrorFromTheLiftOffIsHarmless) {
  // A spline knot at 0.225 and the lift-off at 0.22499999999999995 (as planners compute them):
  // the sliver between them is skipped; the figures are those of the exact lift-off.
  IntervalPlan plan = hand_step(0.6, 0.22499999999999995, zmp_piece(0.0, {}), zmp_piece(0.0, {}));
  plan.axes[0].trajectory.add_piece(zmp_piece(0.225, {}));
  const MarginFigures m = measure_lipm_margin(std::vector<IntervalPlan>{plan}, kHandSole);
  EXPECT_NEAR(m.violation_time, 0.6 - 0.225, 1e-12);
  EXPECT_NEAR(m.violation_integral, (0.6 - 0.225) * 0.02, 1e-14);
}

TEST(LipmZmpMargin, InsideThroughoutGivesZeros) {
  const std::vector<IntervalPlan> plans{hand_interval(0.7, zmp_piece(0.0, {0.01, 0, 0, 0}), zmp_piece(0.0, {}))};
  const MarginFigures m = measure_lipm_margin(plans, kHandSole);
  EXPECT_EQ(m.violation_time, 0.0);
  EXPECT_EQ(m.violation_integral, 0.0);
  EXPECT_NEAR(m.min, 0.04, 1e-15);
  EXPECT_NEAR(m.p5, 0.04, 1e-9);
}

TEST(LipmZmpMargin, ANaNZmpIsRefused) {
  const std::vector<IntervalPlan> plans{
      hand_interval(0.7, zmp_piece(0.0, {std::nan(""), 0, 0, 0}), zmp_piece(0.0, {}))};
  EXPECT_THROW(measure_lipm_margin(plans, kHandSole), std::domain_error);
}

}  // namespace
}  // namespace pedilab

// The predicted support margin against the plans themselves: on bcr's plans of every shipped
// scenario, with their own and with random weights, the margin sampled densely from the plan
// (IntervalPlan::sample and support_region) is least at the ends of each support phase (the
// concavity the prediction rests on), the prediction is those ends' least value, and the lift-off
// rule it replicates gives finish_interval's lift-off exactly. Plus hand-made cases for the
// phases' regions, a start outside the hull and a ZMP that never enters the support sole.
#include <gtest/gtest.h>

#include <algorithm>
#include <limits>

#include "planners/adaptive/support_margin.hpp"
#include "tests/adaptive/adaptive_cases.hpp"

namespace pedilab {
namespace {

const PlannerSettings& settings() { return test::robot_planner_settings(); }

PlanarExponentialZmp zmp_of(const IntervalPlan& plan) {
  return {{plan.axes[0].planned.zmp_start, plan.axes[1].planned.zmp_start},
          {plan.axes[0].planned.zmp_end, plan.axes[1].planned.zmp_end},
          plan.command.beta * plan.omega};
}

double margin_at(const IntervalPlan& plan, double t) {
  return plan.support_region(t, settings().sole).signed_distance(plan.sample(t).zmp);
}

// The support sole's margin at t, whichever phase t is in.
double sole_margin_at(const IntervalPlan& plan, double t) {
  return sole_region(plan.start.feet, other_foot(plan.command.foot), settings().sole).signed_distance(plan.sample(t).zmp);
}

// Wider than a study's bounds, so that some ZMPs leave the support region and some never enter
// the support sole.
std::vector<IntervalPlan> bcr_plans() {
  constexpr test::WeightBounds kWide{{{0.01, 100.0}, {0.01, 100.0}, {0.01, 100.0}, {0.01, 100.0}}};
  const auto bcr = test::make_planner("bcr");
  std::vector<IntervalPlan> out;
  for (const auto& c : test::scenario_cases(12, kWide)) {
    for (IntervalPlan& p : test::plan_case(*bcr, c)) out.push_back(std::move(p));
  }
  return out;
}

TEST(PlanarExponentialZmp, IsThePlansZmpOnBothAxes) {
  for (const IntervalPlan& plan : bcr_plans()) {
    const PlanarExponentialZmp zmp = zmp_of(plan);
    for (double t : {0.0, 0.1 * plan.T, 0.5 * plan.T, plan.T}) {
      const Eigen::Vector2d planned = plan.sample(t).zmp;
      EXPECT_NEAR(zmp.at(t).x(), planned.x(), 1e-15);
      EXPECT_NEAR(zmp.at(t).y(), planned.y(), 1e-15);
    }
  }
}

// Each axis's first entry into the support sole, as finish_interval finds it.
std::array<std::optional<double>, 2> entries_of(const IntervalPlan& plan, const IntervalSupport& support) {
  std::array<std::optional<double>, 2> entries;
  if (!support.stepping) return entries;
  for (std::size_t a = 0; a < 2; ++a) entries[a] = plan.axes[a].trajectory.first_entry(support.sole_ranges[a]);
  return entries;
}

TEST(LiftOffFromEntries, IsFinishIntervalsRule) {
  int fallbacks = 0, stepping = 0;
  for (const IntervalPlan& plan : bcr_plans()) {
    const IntervalSupport support = interval_support(plan, settings());
    const LiftOff lift_off = lift_off_from_entries(support, entries_of(plan, support));
    EXPECT_EQ(lift_off.time, plan.lift_off_time);
    EXPECT_EQ(lift_off.entered, plan.diagnostics.zmp_entered_support);
    stepping += support.stepping;
    fallbacks += !lift_off.entered;
  }
  EXPECT_GT(stepping, 100);
  EXPECT_GT(fallbacks, 0) << "no random weights made the ZMP miss the sole: the fallback is untested";
}

// Every sample of each phase at least its ends' least margin, and the prediction the least of
// those ends but the rule's own edge contact at lift-off.
TEST(PredictedSupportMargin, IsTheLeastMarginOfThePlanButTheLiftOffEdge) {
  constexpr int kSamples = 2000;
  int outside = 0, left_again = 0;
  for (const IntervalPlan& plan : bcr_plans()) {
    const IntervalSupport support = interval_support(plan, settings());
    const LiftOff lift_off = lift_off_from_entries(support, entries_of(plan, support));
    const double Ts = plan.lift_off_time;
    const bool stepping = support.stepping;
    // The phases' ends, each in its own region, from the plan's own evaluation.
    const double hull_start = margin_at(plan, 0.0);
    const double hull_end = margin_at(plan, stepping ? Ts : plan.T);
    double expected = std::min(hull_start, hull_end);
    double least_double = std::numeric_limits<double>::infinity();
    double least_single = std::numeric_limits<double>::infinity();
    for (int i = 0; i <= kSamples; ++i) {
      const double t = plan.T * i / kSamples;
      double& least = stepping && t > Ts ? least_single : least_double;
      least = std::min(least, margin_at(plan, t));
    }
    EXPECT_GE(least_double, expected - 1e-12) << "double support dips between its ends";
    if (stepping) {
      const double sole_end = sole_margin_at(plan, plan.T);
      const double sole_lift = sole_margin_at(plan, Ts);
      EXPECT_GE(least_single, std::min(sole_end, sole_lift) - 1e-12) << "single support dips between its ends";
      if (lift_off.entering_axis >= 0) {
        const auto a = static_cast<std::size_t>(lift_off.entering_axis);
        const double coordinate = plan.sample(Ts).zmp(lift_off.entering_axis);
        const Range& range = support.sole_ranges[a];
        EXPECT_NEAR(std::min(std::abs(coordinate - range.lower), std::abs(coordinate - range.upper)), 0.0, 1e-12)
            << "the rule lifts as the later axis reaches the sole's edge";
        if (sole_lift < -1e-12) {
          expected = std::min(expected, sole_lift);  // the other axis has left the sole again
          ++left_again;
        }
      } else {
        expected = std::min(expected, sole_lift);
      }
      expected = std::min(expected, sole_end);
    }
    const double predicted = predicted_support_margin(zmp_of(plan), support, lift_off);
    EXPECT_NEAR(predicted, expected, 1e-12);
    // Nothing below the prediction but the approach to the lift-off edge, which is >= 0.
    EXPECT_GE(std::min(least_double, least_single), std::min(predicted, 0.0) - 1e-12);
    outside += predicted < 0.0;
  }
  EXPECT_GT(outside, 0) << "no case leaves the support region: the negative side is untested";
  EXPECT_GT(left_again, 0) << "no axis leaves the sole before the other enters: that case is untested";
}

// Hand-made: feet side by side 94 mm apart, the sole 96.2 x 69.2 mm (UT-mu2's).
IntervalPlan standing_plan(StepFoot foot) {
  IntervalPlan plan;
  plan.start.feet.left = {0.0, 0.047, 0.0};
  plan.start.feet.right = {0.0, -0.047, 0.0};
  plan.command.foot = foot;
  plan.command.beta = 0.5;
  plan.T = 0.5;
  plan.omega = 5.8;
  return plan;
}

TEST(PredictedSupportMargin, MeasuresAStartOutsideTheHull) {
  const IntervalPlan plan = standing_plan(StepFoot::Stay);
  const IntervalSupport support = interval_support(plan, settings());
  const double top = 0.047 + 0.5 * settings().sole.width;
  // From 2 mm above the hull's top edge toward its centre: the start is the least margin.
  const PlanarExponentialZmp zmp{{0.0, top + 0.002}, {0.0, 0.0}, 0.5 * 5.8};
  EXPECT_NEAR(predicted_support_margin(zmp, support, lift_off_from_entries(support, {})), -0.002, 1e-15);
}

TEST(PredictedSupportMargin, CountsTheSoleAtAFallbackLiftOff) {
  // A left kick whose ZMP heads for a point beside the right sole's inner edge and never enters:
  // the foot lifts at the fallback time with the ZMP outside the support sole.
  const IntervalPlan plan = standing_plan(StepFoot::Left);
  const IntervalSupport support = interval_support(plan, settings());
  const double inner_edge = -0.047 + 0.5 * settings().sole.width;
  const PlanarExponentialZmp zmp{{0.0, 0.047}, {0.0, inner_edge + 0.01}, 0.5 * 5.8};
  const LiftOff lift_off = lift_off_from_entries(support, {0.0, std::nullopt});
  ASSERT_FALSE(lift_off.entered);
  EXPECT_EQ(lift_off.time, settings().fallback_lift_off_share * plan.T);
  const double at_lift = inner_edge - zmp.at(lift_off.time).y();  // outside: negative
  EXPECT_NEAR(predicted_support_margin(zmp, support, lift_off), at_lift, 1e-15);
  EXPECT_LT(at_lift, -0.01);
}

TEST(PredictedSupportMargin, TakesTheSoleAfterLiftOffAndTheHullBefore) {
  // The ZMP starts between the feet and ends 5 mm inside the right sole's outer edge: with
  // lift-off at the entry the least margin is that end; with no lift-off (an S interval) the same
  // path lies well inside the hull.
  const IntervalPlan kick = standing_plan(StepFoot::Left);
  const IntervalSupport support = interval_support(kick, settings());
  const double outer_edge = -0.047 - 0.5 * settings().sole.width;
  const PlanarExponentialZmp zmp{{0.0, 0.0}, {0.0, outer_edge + 0.005 - 1e-4}, 10.0};
  const double entry = 0.05;  // any time in (0, T): the sole's margin there is not counted
  const double predicted = predicted_support_margin(zmp, support, {entry, true});
  EXPECT_NEAR(predicted, zmp.at(kick.T).y() - outer_edge, 1e-15);
  EXPECT_GT(predicted, 0.004);
  const IntervalSupport stay = interval_support(standing_plan(StepFoot::Stay), settings());
  EXPECT_NEAR(predicted_support_margin(zmp, stay, {0.0, true}), predicted, 1e-15)
      << "the hull's outer edge is the sole's";
  const PlanarExponentialZmp inner{{0.0, 0.0}, {0.0, -0.02}, 10.0};
  EXPECT_NEAR(predicted_support_margin(inner, stay, {0.0, true}), 0.5 * settings().sole.length, 1e-15)
      << "between the feet the hull's nearest edges are the soles' fronts and backs";
}

}  // namespace
}  // namespace pedilab

// bcr-adaptive against its definition, through the registry: with one candidate it is bcr bit for
// bit; its choice is the least score over every candidate pair, each pair planned and scored on
// its own (so the pruning and the margin prediction are exact), never worse than the command's
// own weights, with the chosen weights and steps in the plan; on the step variation's outward
// step, where bcr's LIPM ZMP leaves the support region, it stays inside when the required margin
// asks for it; the contract's NaN guard still refuses a non-finite interval.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include <fmt/format.h>

#include "planners/adaptive/adaptive_options.hpp"
#include "planners/adaptive/adaptive_planner.hpp"
#include "planners/adaptive/candidate_score.hpp"
#include "planners/adaptive/weight_family.hpp"
#include "tests/adaptive/adaptive_cases.hpp"

namespace pedilab {
namespace {

const PlannerSettings& settings() { return test::robot_planner_settings(); }

AdaptiveOptions options_of(const OptionValues& overrides) {
  return adaptive_options_schema().build(adaptive_options_schema().descriptors().resolve(overrides));
}

void expect_same_plan(const IntervalPlan& a, const IntervalPlan& b, const std::string& where) {
  for (std::size_t i = 0; i < 2; ++i) {
    const LipmPiece& p = a.axes[i].trajectory.pieces().front();
    const LipmPiece& q = b.axes[i].trajectory.pieces().front();
    EXPECT_EQ(a.axes[i].trajectory.pieces().size(), 1u) << where;
    EXPECT_EQ(p.zmp_poly, q.zmp_poly) << where;
    EXPECT_EQ(p.exp_amplitude, q.exp_amplitude) << where;
    EXPECT_EQ(p.C1, q.C1) << where;
    EXPECT_EQ(p.C2, q.C2) << where;
    EXPECT_EQ(a.axes[i].planned.com_end, b.axes[i].planned.com_end) << where;
    EXPECT_EQ(a.axes[i].planned.velocity_end, b.axes[i].planned.velocity_end) << where;
    EXPECT_EQ(a.axes[i].problem.weights.q1, b.axes[i].problem.weights.q1) << where;
    EXPECT_EQ(a.axes[i].problem.weights.q2, b.axes[i].problem.weights.q2) << where;
  }
  EXPECT_EQ(a.lift_off_time, b.lift_off_time) << where;
}

TEST(BcrAdaptive, WithOneCandidateIsBcrBitForBit) {
  const auto bcr = test::make_planner("bcr");
  for (const OptionValues& one :
       {OptionValues({{"span_decades", 0.0}}), OptionValues({{"candidates_each_side", 0.0}})}) {
    const auto adaptive = test::make_planner("bcr-adaptive", one);
    for (const auto& c : test::scenario_cases(2)) {
      const auto expected = test::plan_case(*bcr, c);
      const auto got = test::plan_case(*adaptive, c);
      ASSERT_EQ(got.size(), expected.size());
      for (std::size_t k = 0; k < got.size(); ++k) {
        expect_same_plan(got[k], expected[k], fmt::format("{}, interval {}", c.label, k));
        EXPECT_STREQ(got[k].diagnostics.detail, "steps x+0 y+0");
      }
    }
  }
}

// Every pair of the family planned by bcr with its weights and scored from the finished plan:
// the planner's choice is the least score of those within the goal slack (its pruning skips no
// winner, its prediction is the plan's).
TEST(BcrAdaptive, ChoosesTheLeastScoreOfEveryCandidatePair) {
  const auto bcr = test::make_planner("bcr");
  const std::vector<OptionValues> variants{
      {}, OptionValues({{"span_decades", 2.0}, {"required_margin", 0.01}, {"tradeoff", 1.0}}),
      OptionValues({{"span_decades", 0.5}, {"candidates_each_side", 4.0}, {"required_margin", 0.0}}),
      OptionValues({{"span_decades", 2.0}, {"required_margin", 0.02}, {"tradeoff", 100.0}, {"goal_slack", 1.0}})};
  for (const OptionValues& overrides : variants) {
    const AdaptiveOptions o = options_of(overrides);
    const WeightFamily family(o.span_decades, o.candidates_each_side);
    const auto adaptive = test::make_planner("bcr-adaptive", overrides);
    for (const auto& c : test::scenario_cases(2)) {
      for (const IntervalPlan& plan : test::plan_case(*adaptive, c)) {
        const std::string where = fmt::format("{}, {}, t0 x {:.3f}", c.label, plan.diagnostics.detail,
                                              plan.start.com.position.x());
        const double own_goal = score_plan(test::replan(*bcr, plan, plan.command.weights), settings(), o).goal_cost;
        double least = std::numeric_limits<double>::infinity();
        for (int i = 0; i < family.size(); ++i) {
          for (int j = 0; j < family.size(); ++j) {
            const IntervalPlan pair = test::replan(*bcr, plan, {family.candidate(plan.command.weights[0], i),
                                                                family.candidate(plan.command.weights[1], j)});
            const CandidateScore s = score_plan(pair, settings(), o);
            if (s.goal_cost <= own_goal + o.goal_slack) least = std::min(least, s.value);
          }
        }
        const CandidateScore chosen = score_plan(plan, settings(), o);
        EXPECT_NEAR(chosen.value, least, 1e-15) << where;
        EXPECT_LE(chosen.goal_cost, own_goal + o.goal_slack + 1e-15) << where;
      }
    }
  }
}

TEST(BcrAdaptive, IsNeverWorseInTheScoreThanTheCommandsWeights) {
  const auto bcr = test::make_planner("bcr");
  const auto adaptive = test::make_planner("bcr-adaptive");
  const AdaptiveOptions o;
  int better = 0, intervals = 0;
  for (const auto& c : test::scenario_cases(8)) {
    for (const IntervalPlan& plan : test::plan_case(*adaptive, c)) {
      const IntervalPlan own = test::replan(*bcr, plan, plan.command.weights);
      const double chosen = score_plan(plan, settings(), o).value;
      const double commanded = score_plan(own, settings(), o).value;
      EXPECT_LE(chosen, commanded) << c.label;
      better += chosen < commanded;
      ++intervals;
    }
  }
  EXPECT_GT(better, intervals / 4) << "the family rarely improves on the command: the test shows little";
}

TEST(BcrAdaptive, PutsTheChosenWeightsAndStepsInThePlan) {
  const AdaptiveOptions o;
  const WeightFamily family(o.span_decades, o.candidates_each_side);
  const auto adaptive = test::make_planner("bcr-adaptive");
  int moved = 0;
  for (const auto& c : test::scenario_cases(1)) {
    for (const IntervalPlan& plan : test::plan_case(*adaptive, c)) {
      std::array<int, 2> steps{};
      for (std::size_t a = 0; a < 2; ++a) {
        const RelaxationWeights& w = plan.axes[a].problem.weights;
        const RelaxationWeights& commanded = plan.command.weights[a];
        EXPECT_EQ(w.q3, commanded.q3);
        EXPECT_EQ(w.q4, commanded.q4);
        const double step = std::log10(w.q1 / commanded.q1) * family.each_side() / o.span_decades;
        steps[a] = static_cast<int>(std::lround(step));
        EXPECT_NEAR(step, steps[a], 1e-9) << c.label;
        EXPECT_DOUBLE_EQ(w.q2 / commanded.q2, w.q1 / commanded.q1);
        moved += steps[a] != 0;
      }
      EXPECT_STREQ(plan.diagnostics.detail, candidate_steps_label(steps[0], steps[1])) << c.label;
      EXPECT_GE(plan.diagnostics.iterations, 1);
      EXPECT_LE(plan.diagnostics.iterations, family.size() * family.size());
    }
  }
  EXPECT_GT(moved, 0);
}

// The step variation's outward step (interval 3: the left foot back from 9 cm out) kicks the
// LIPM ZMP 1.3 mm outside the hull with the paper's weights.
TEST(BcrAdaptive, KeepsTheStepVariationsOutwardKickInsideWhenTheMarginAsksForIt) {
  const Scenario s = test::shipped_scenario("step-variation");
  const test::ScenarioCase c{s.name, s.initial, s.steps};
  const auto least_margin = [&](const std::vector<IntervalPlan>& plans, std::size_t& where) {
    double least = std::numeric_limits<double>::infinity();
    for (std::size_t k = 0; k < plans.size(); ++k) {
      const IntervalPlan& plan = plans[k];
      for (int i = 0; i <= 4000; ++i) {
        const double t = plan.T * i / 4000.0;
        const double m = plan.support_region(t, settings().sole).signed_distance(plan.sample(t).zmp);
        if (m < least) least = m, where = k;
      }
    }
    return least;
  };
  std::size_t bcr_where = 0, adaptive_where = 0;
  const double bcr = least_margin(test::plan_case(*test::make_planner("bcr"), c), bcr_where);
  ASSERT_LT(bcr, -1e-3) << "bcr no longer leaves the support region here: the test shows nothing";
  EXPECT_EQ(bcr_where, 3u);
  for (const OptionValues& asking : {OptionValues{}, OptionValues({{"required_margin", 0.002}})}) {
    const auto adaptive = test::make_planner("bcr-adaptive", asking);
    const double kept = least_margin(test::plan_case(*adaptive, c), adaptive_where);
    EXPECT_GE(kept, 0.0) << "interval " << adaptive_where;
  }
}

TEST(BcrAdaptive, RefusesANonFiniteIntervalAsBcrDoes) {
  // e^{w T} overflows for a 200 s interval: every candidate is non-finite.
  const Scenario s = test::shipped_scenario("walk-forward");
  std::vector<StepCommand> commands{s.steps.front()};
  commands.front().T = 200.0;
  IntervalPlan out;
  for (const std::string name : {"bcr", "bcr-adaptive"}) {
    const auto planner = test::make_planner(name);
    auto workspace = planner->make_workspace();
    EXPECT_THROW(planner->plan({s.initial, commands}, *workspace, out), NumericalError) << name;
  }
}

}  // namespace
}  // namespace pedilab

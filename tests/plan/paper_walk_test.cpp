// The forward walk with the paper's weights against the figures the paper reports (Sec. V):
// COM goal gap below 8 mm (x) and 7 mm (y); the relaxed ZMP end (the paper's xZT) within 12 mm of
// the desired one in steady steps and 20 mm in the stop. The start-ZMP gap (loosely weighted by
// q1) is reported, not bounded.
#include <gtest/gtest.h>

#include "core/metrics/plan_metrics.hpp"
#include "experiments/plan/plan_runner.hpp"
#include "experiments/registry/default_registries.hpp"
#include "tests/support/robot_settings.hpp"
#include "tests/support/scenarios.hpp"

namespace pedilab {
namespace {

class PaperWalk : public ::testing::Test {
 protected:
  void SetUp() override {
    const Scenario scenario = test::shipped_scenario("walk-forward");
    const auto planner = default_registries().planners.create("bcr", settings_);
    auto workspace = planner->make_workspace();
    run_ = run_plan("bcr", *planner, *workspace, scenario);
    metrics_ = compute_plan_metrics(run_.plans, settings_.sole);
  }
  PlannerSettings settings_ = test::robot_planner_settings();
  PlanRun run_;
  PlanMetrics metrics_;
};

TEST_F(PaperWalk, UsesThePaperWeightsAndStopsThreeTimes) {
  const Scenario s = test::shipped_scenario("walk-forward");
  EXPECT_DOUBLE_EQ(s.steps[0].weights[0].q1, 16.0);
  EXPECT_DOUBLE_EQ(s.steps[0].weights[0].q4, 18.0);
  EXPECT_DOUBLE_EQ(s.steps[0].weights[1].q2, 0.12);
  int stops = 0;
  for (const auto& c : s.steps) stops += c.foot == StepFoot::Stay && c.alpha.isZero() ? 1 : 0;
  EXPECT_EQ(stops, 3);
}

TEST_F(PaperWalk, ComGoalGapsAreWithinThePapersFigures) {
  EXPECT_LT(metrics_.axes[0].com_goal_gap_max, 0.008);
  EXPECT_LT(metrics_.axes[1].com_goal_gap_max, 0.007);
  RecordProperty("com_goal_gap_x_mm", std::to_string(1e3 * metrics_.axes[0].com_goal_gap_max));
  RecordProperty("com_goal_gap_y_mm", std::to_string(1e3 * metrics_.axes[1].com_goal_gap_max));
}

TEST_F(PaperWalk, GoalZmpGapsAreWithinThePapersFigures) {
  for (const auto& axis : metrics_.axes) {
    EXPECT_LT(axis.relaxed_zmp_end_gap_max.step, 0.012);
    EXPECT_LT(axis.relaxed_zmp_end_gap_max.stay, 0.020);
  }
  RecordProperty("zmp_start_gap_x_mm", std::to_string(1e3 * metrics_.axes[0].relaxed_zmp_start_gap_max.step));
  RecordProperty("zmp_start_gap_y_mm", std::to_string(1e3 * metrics_.axes[1].relaxed_zmp_start_gap_max.step));
}

TEST_F(PaperWalk, TheZmpFunctionStopsShortOfItsRelaxedEnd) {
  // The paper's ZMP (10) decays toward xZT and reaches zmp(T) = xZT + (xZ0 - xZT) e^{-beta w T}:
  // measured on the trajectory, the end gap is the relaxed one plus what is left of the kick.
  for (std::size_t a = 0; a < 2; ++a) {
    const AxisPlanMetrics& axis = metrics_.axes[a];
    EXPECT_GE(axis.zmp_end_gap_max.step, axis.relaxed_zmp_end_gap_max.step - 1e-12);
    EXPECT_DOUBLE_EQ(axis.zmp_start_gap_max.step, axis.relaxed_zmp_start_gap_max.step) << "xZ0 = zmp(0)";
  }
  EXPECT_GT(metrics_.axes[1].zmp_end_gap_max.step, 5.0 * metrics_.axes[1].relaxed_zmp_end_gap_max.step);
}

TEST_F(PaperWalk, TheStopBringsTheComToRestAboveTheStance) {
  const PlannerState end = run_.plans.back().end_state();
  EXPECT_NEAR(end.com.position.x(), 0.15, 0.005);
  EXPECT_NEAR(end.com.position.y(), 0.0, 0.005);
  EXPECT_LT(end.com.velocity.head<2>().norm(), 0.03);
  // Each repeated stop command shrinks the remaining goal error (the paper's reason for three).
  double previous = 1.0;
  for (std::size_t k = 4; k < run_.plans.size(); ++k) {
    const auto& x = run_.plans[k].axes[0];
    const double gap = std::abs(x.planned.com_end - x.problem.desired.com_end);
    EXPECT_LT(gap, previous) << k;
    previous = gap;
  }
}

TEST_F(PaperWalk, TheLipmZmpStaysInTheSupportRegion) {
  EXPECT_GE(metrics_.zmp_margin.min, -1e-9);
  EXPECT_LT(metrics_.zmp_margin.violation_time, 1e-9);
  EXPECT_LT(metrics_.zmp_margin.violation_integral, 1e-15);
  EXPECT_GT(metrics_.zmp_margin.p5, 0.002) << "mostly well inside";
  EXPECT_TRUE(metrics_.lift_off_fallbacks.empty());
}

}  // namespace
}  // namespace pedilab

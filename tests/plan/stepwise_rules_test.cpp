// The stepwise planner on every shipped scenario obeys the rules of Sec. III (eq. (23)-(28)):
// desired values from the command, continuity between intervals, lift-off, swing and vertical COM.
#include <gtest/gtest.h>

#include <cmath>

#include "experiments/plan/plan_runner.hpp"
#include "experiments/registry/default_registries.hpp"
#include "tests/support/robot_settings.hpp"
#include "tests/support/scenarios.hpp"

namespace pedilab {
namespace {

class StepwiseRules : public ::testing::TestWithParam<std::filesystem::path> {
 protected:
  void SetUp() override {
    scenario_ = load_scenario(GetParam());
    planner_ = default_registries().planners.create("bcr", settings_);
    auto workspace = planner_->make_workspace();
    run_ = run_plan("bcr", *planner_, *workspace, scenario_);
  }
  PlannerSettings settings_ = test::robot_planner_settings();
  Scenario scenario_;
  std::unique_ptr<const Planner> planner_;
  PlanRun run_;
};

TEST_P(StepwiseRules, EachIntervalStartsExactlyWhereThePreviousEnded) {
  PlannerState expected = scenario_.initial;
  for (std::size_t k = 0; k < run_.plans.size(); ++k) {
    const IntervalPlan& plan = run_.plans[k];
    EXPECT_EQ(plan.start.com.position, expected.com.position) << "interval " << k;
    EXPECT_EQ(plan.start.com.velocity, expected.com.velocity) << "interval " << k;
    EXPECT_EQ(plan.start.feet.left, expected.feet.left) << "interval " << k;
    EXPECT_EQ(plan.start.feet.right, expected.feet.right) << "interval " << k;
    for (std::size_t a = 0; a < 2; ++a) {
      // The problem's initial state is the reached state, bit for bit, and the trajectory
      // reproduces it to rounding.
      EXPECT_EQ(plan.axes[a].problem.initial.position, expected.com.position(a));
      EXPECT_EQ(plan.axes[a].problem.initial.velocity, expected.com.velocity(a));
      const AxisSample s = plan.axes[a].trajectory.evaluate(0.0);
      EXPECT_NEAR(s.position, expected.com.position(a), 1e-14);
      EXPECT_NEAR(s.velocity, expected.com.velocity(a), 1e-13);
    }
    expected = plan.end_state();
  }
}

TEST_P(StepwiseRules, DesiredBoundaryValuesFollowEquations23To26) {
  for (std::size_t k = 0; k < run_.plans.size(); ++k) {
    const IntervalPlan& plan = run_.plans[k];
    const StepCommand& c = scenario_.steps[k];
    EXPECT_DOUBLE_EQ(plan.omega, std::sqrt(9.80665 / plan.start.com.position.z()));
    for (int a = 0; a < 2; ++a) {
      const IntervalProblem& p = plan.axes[static_cast<std::size_t>(a)].problem;
      double goal = c.target(a), kick = c.target(a), support = c.target(a);
      if (c.foot != StepFoot::Stay) {
        const Feet& f = plan.start.feet;
        support = (c.foot == StepFoot::Left ? f.right : f.left)(a);
        kick = (c.foot == StepFoot::Left ? f.left : f.right)(a);
        goal = 0.5 * (c.target(a) + support);
      }
      EXPECT_DOUBLE_EQ(p.desired.com_end, goal) << k;
      EXPECT_DOUBLE_EQ(p.desired.zmp_start, kick) << k;
      EXPECT_DOUBLE_EQ(p.desired.zmp_end, support) << k;
      EXPECT_DOUBLE_EQ(p.desired.velocity_end, c.alpha(a) * (goal - plan.start.com.position(a)) / c.T) << k;
      EXPECT_EQ(p.T, c.T);
      EXPECT_EQ(p.beta, c.beta);
    }
  }
}

TEST_P(StepwiseRules, TheKickingFootLiftsOnceTheZmpIsInTheSupportSoleAndLands) {
  for (std::size_t k = 0; k < run_.plans.size(); ++k) {
    const IntervalPlan& plan = run_.plans[k];
    const StepCommand& c = scenario_.steps[k];
    if (c.foot == StepFoot::Stay) {
      EXPECT_FALSE(plan.swing.active);
      EXPECT_EQ(plan.feet_end.left, plan.start.feet.left);
      EXPECT_EQ(plan.feet_end.right, plan.start.feet.right);
      continue;
    }
    ASSERT_TRUE(plan.diagnostics.zmp_entered_support) << k;
    const double Ts = plan.lift_off_time;
    const Eigen::Vector3d support = plan.start.feet.of(other_foot(c.foot));
    // Ts is the later of the two axes' entries, and the ZMP is in the sole from then on.
    EXPECT_DOUBLE_EQ(Ts, std::max(plan.axes[0].zmp_entry_time, plan.axes[1].zmp_entry_time));
    for (double t = Ts + 1e-9; t <= plan.T; t += 0.01) {
      const PlanSample s = plan.sample(t);
      EXPECT_GE(sole_region(plan.start.feet, other_foot(c.foot), settings_.sole).signed_distance(s.zmp), -1e-9)
          << "interval " << k << " t " << t;
    }
    const Eigen::Vector3d start = plan.start.feet.of(c.foot);
    EXPECT_EQ(plan.swing.position(0.5 * Ts), start);
    EXPECT_EQ(plan.sample(plan.T).feet.of(c.foot), c.target);
    EXPECT_EQ(plan.feet_end.of(c.foot), c.target);
    EXPECT_EQ(plan.sample(0.5 * plan.T).feet.of(other_foot(c.foot)), support);
    // The heading: the kicking foot's own until lift-off, the command's at landing, turned on the
    // swing's profile (half way at the swing's middle); the support foot's never changes.
    EXPECT_EQ(plan.sample(0.5 * Ts).feet.yaw_of(c.foot), plan.start.feet.yaw_of(c.foot));
    EXPECT_EQ(plan.sample(plan.T).feet.yaw_of(c.foot), c.yaw);
    EXPECT_EQ(plan.sample(0.5 * plan.T).feet.yaw_of(other_foot(c.foot)), plan.start.feet.yaw_of(other_foot(c.foot)));
    EXPECT_NEAR(plan.swing.yaw(0.5 * (Ts + plan.T)), 0.5 * (plan.start.feet.yaw_of(c.foot) + c.yaw), 1e-12);
    // Eq. (28): the lift height at the middle of the swing, for a level step.
    const double middle = 0.5 * (Ts + plan.T);
    if (std::abs(c.target.z() - start.z()) < 1e-12) {
      EXPECT_NEAR(plan.swing.position(middle).z(), start.z() + c.lift, 1e-12);
    }
  }
}

TEST_P(StepwiseRules, VerticalComFollowsEquation9) {
  for (const IntervalPlan& plan : run_.plans) {
    EXPECT_EQ(plan.sample(0.0).com.z(), plan.start.com.position.z());
    EXPECT_NEAR(plan.sample(plan.T).com.z(), plan.command.com_height, 1e-15);
    EXPECT_NEAR(plan.sample(0.0).com_velocity.z(), 0.0, 1e-15);
    EXPECT_NEAR(plan.sample(plan.T).com_velocity.z(), 0.0, 1e-12);
    EXPECT_NEAR(plan.sample(0.0).com_acceleration.z(), 0.0, 1e-15);
  }
}

std::string scenario_name(const ::testing::TestParamInfo<std::filesystem::path>& info) {
  std::string name = info.param.stem().string();
  for (char& c : name) c = std::isalnum(static_cast<unsigned char>(c)) ? c : '_';
  return name;
}

INSTANTIATE_TEST_SUITE_P(Shipped, StepwiseRules, ::testing::ValuesIn(test::shipped_scenarios()),
                         scenario_name);

}  // namespace
}  // namespace pedilab

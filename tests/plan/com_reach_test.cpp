// The shared divergence check (core/planning/com_reach.hpp, run by finish_interval for every
// planner): a planner that claims Solved for a runaway COM is reported Diverged with where and
// how far; the closed-form certificate never passes a COM beyond the reach (checked against the
// samples on every registered planner's pieces: exponential in both forms, cubic, chained); the
// bound is the leg's reach, or the COM height without a robot model.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <memory>
#include <string>
#include <vector>

#include "core/planning/com_reach.hpp"
#include "core/planning/plan_sequence.hpp"
#include "experiments/plan/plan_runner.hpp"
#include "experiments/registry/default_registries.hpp"
#include "tests/support/registry_cases.hpp"
#include "tests/support/robot_settings.hpp"
#include "tests/support/scenarios.hpp"

namespace pedilab {
namespace {

// Holds the ZMP `offset` behind the COM's start on both axes for the whole interval and says it
// solved: the COM runs away as offset (cosh(w t) - 1), 0.41 m at T = 0.5 s for 5 cm.
class RunawayPlanner final : public PlannerWith<PlannerWorkspace> {
 public:
  RunawayPlanner(const PlannerSettings& settings, double offset) : PlannerWith(settings), offset_(offset) {}

 protected:
  void plan_axes(const PlanRequest&, PlannerWorkspace&, IntervalPlan& out) const override {
    for (AxisPlan& axis : out.axes) {
      const double x0 = axis.problem.initial.position;
      axis.trajectory.reset(out.omega, out.T);
      axis.trajectory.add_piece(AxisTrajectory::piece_from_state(out.omega, 0.0, x0, axis.problem.initial.velocity,
                                                                 {x0 - offset_, 0.0, 0.0, 0.0}));
      axis.planned = trajectory_boundary(axis.trajectory);
    }
    out.diagnostics.detail = "claims to have solved";
  }

 private:
  double offset_;
};

double distance_at(const IntervalPlan& plan, const SoleGeometry& sole, double t) {
  return -plan.support_region(t, sole).signed_distance(plan.sample(t).com.head<2>());
}

TEST(ComReach, ARunawayComIsReportedDivergedWhereItIsFarthest) {
  const PlannerSettings settings = test::robot_planner_settings();  // no model: the COM height, 0.29 m
  const Scenario scenario = test::shipped_scenario("walk-forward");
  const RunawayPlanner planner(settings, 0.05);
  auto workspace = planner.make_workspace();
  std::vector<IntervalPlan> plans;
  plan_sequence(planner, *workspace, scenario.initial, std::span(scenario.steps).first(1), plans);
  const IntervalPlan& plan = plans.front();
  ASSERT_EQ(plan.diagnostics.status, SolveStatus::Diverged);
  const ComExcursion& e = plan.diagnostics.com_excursion;
  EXPECT_DOUBLE_EQ(e.reach, scenario.initial.com.position.z());
  // Monotone runaway: farthest at T, exactly the distance there.
  EXPECT_EQ(e.time, plan.T);
  EXPECT_NEAR(e.distance, distance_at(plan, settings.sole, plan.T), 1e-15);
  EXPECT_GT(e.distance, e.reach);
  EXPECT_EQ(describe_outcome(plan.diagnostics),
            fmt::format("diverged: the COM {:.3f} m from the support region at t = {:.3f} s, beyond the reach {:.3f} m",
                        e.distance, plan.T, e.reach));
  // A planner's own failure is kept: the check only ever turns Solved into Diverged.
  const RunawayPlanner gentle(settings, 0.001);
  plan_sequence(gentle, *gentle.make_workspace(), scenario.initial, std::span(scenario.steps).first(1), plans);
  EXPECT_EQ(plans.front().diagnostics.status, SolveStatus::Solved);
}

TEST(ComReach, TheBoundIsTheLegsReachOrTheComHeight) {
  PlannerSettings settings = test::robot_planner_settings();
  IntervalPlan plan;
  plan.vertical = {0.29, 0.31, 0.5};
  settings.ground_height = 0.01;
  EXPECT_DOUBLE_EQ(com_reach_bound(settings, plan), 0.30);  // the larger height above the ground
  settings.leg_reach = 0.25;
  EXPECT_DOUBLE_EQ(com_reach_bound(settings, plan), 0.25);
  for (double bad : {-0.1, std::numeric_limits<double>::quiet_NaN(), std::numeric_limits<double>::infinity()}) {
    settings.leg_reach = bad;
    EXPECT_THROW(check_planner_settings(settings), std::invalid_argument) << bad;
  }
}

// Every registered planner's default plans of two shipped scenarios, and bcr's at beta = 1 (the
// Beta1 form) and next to it (the General form's large cancelling terms): with the reach just
// below the farthest of the check's own samples the COM is reported there, just above it not.
// A certificate that passed a COM beyond the reach would fail the first.
class ComReachOnPlannersPieces : public ::testing::TestWithParam<std::string> {};

void expect_exact_at_the_samples(const PlanRun& run, const SoleGeometry& sole, const std::string& what) {
  for (std::size_t k = 0; k < run.plans.size(); ++k) {
    const IntervalPlan& plan = run.plans[k];
    double farthest = -std::numeric_limits<double>::infinity(), at = 0.0;
    for (int i = 0; i <= 64; ++i) {
      const double t = i == 64 ? plan.T : plan.T * i / 64;
      if (const double d = distance_at(plan, sole, t); d > farthest) farthest = d, at = t;
    }
    EXPECT_FALSE(com_beyond_reach(plan, sole, std::max(farthest, 0.0) + 1e-12)) << what << " interval " << k;
    if (!(farthest > 0.0)) continue;  // inside throughout: no reach below it
    const auto found = com_beyond_reach(plan, sole, farthest - 1e-12);
    ASSERT_TRUE(found) << what << " interval " << k << ": the COM " << farthest << " m out at t = " << at;
    EXPECT_EQ(found->distance, farthest) << what << " interval " << k;
    EXPECT_EQ(found->time, at) << what << " interval " << k;
  }
}

TEST_P(ComReachOnPlannersPieces, ReportsTheFarthestSampleBeyondAnyReachAndNothingWithin) {
  const PlannerSettings settings = test::robot_planner_settings();
  const auto planner = default_registries().planners.create(GetParam(), settings);
  auto workspace = planner->make_workspace();
  for (const char* name : {"walk-forward", "step-variation"}) {
    const PlanRun run = run_plan(GetParam(), *planner, *workspace, test::shipped_scenario(name));
    expect_exact_at_the_samples(run, settings.sole, GetParam() + " on " + name);
  }
}

TEST(ComReach, ExactAtTheSamplesInBothFormsOfTheExponentialZmp) {
  const PlannerSettings settings = test::robot_planner_settings();
  for (double beta : {1.0, 1.0 + 1e-6, 3.0}) {
    const auto planner = default_registries().planners.create("bcr", settings, OptionValues({{"beta", beta}}));
    auto workspace = planner->make_workspace();
    const PlanRun run = run_plan("bcr", *planner, *workspace, test::shipped_scenario("walk-forward"));
    expect_exact_at_the_samples(run, settings.sole, fmt::format("bcr beta {}", beta));
  }
}

std::string planner_case_name(const ::testing::TestParamInfo<std::string>& info) { return test::test_name(info.param); }

INSTANTIATE_TEST_SUITE_P(Registry, ComReachOnPlannersPieces, ::testing::ValuesIn(default_registries().planners.names()),
                         planner_case_name);

}  // namespace
}  // namespace pedilab

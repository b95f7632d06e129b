// Every spline-ZMP planner (nlp-ipopt, nlp-nlopt, nls-ceres, nlp-qp: the registered SplineNlp
// family) on its common problem: the support rows hold at the samples, the margin between them
// (up to the declared between_samples, densely checked against the shrunk region), the initial
// state is met exactly, the trajectory solves the LIPM, the walk reaches its goals, the knots agree
// with nlp-ipopt's interval by interval, statuses are reported.
#include <gtest/gtest.h>

#include <cmath>
#include <map>
#include <memory>

#include "experiments/plan/plan_runner.hpp"
#include "tests/baselines/spline_cases.hpp"
#include "tests/support/lipm_integration.hpp"
#include "tests/support/scenarios.hpp"
#include "tests/support/skip_unless_built.hpp"

namespace pedilab {
namespace {

// Every shipped scenario planned once per planner and process (the dense tests share them).
const std::vector<PlanRun>& scenario_runs(const std::string& planner) {
  static std::map<std::string, std::vector<PlanRun>> cache;
  std::vector<PlanRun>& runs = cache[planner];
  if (runs.empty()) {
    const auto p = default_registries().planners.create(planner, test::robot_planner_settings());
    auto ws = p->make_workspace();
    for (const auto& path : test::shipped_scenarios()) runs.push_back(run_plan(planner, *p, *ws, load_scenario(path)));
  }
  return runs;
}

class SplinePlanner : public ::testing::TestWithParam<std::string> {
 protected:
  SplineZmpOptions options_ = test::spline_options(GetParam());
};

TEST_P(SplinePlanner, HoldsItsRowsAtTheSamplesOnEveryShippedScenario) {
  for (const PlanRun& run : scenario_runs(GetParam())) {
    for (std::size_t k = 0; k < run.plans.size(); ++k) {
      const IntervalPlan& plan = run.plans[k];
      SCOPED_TRACE(::testing::Message() << "interval " << k);
      ASSERT_EQ(plan.diagnostics.status, SolveStatus::Solved) << plan.diagnostics.detail;
      EXPECT_TRUE(plan.diagnostics.zmp_entered_support);
      const auto problem = test::problem_of(plan, options_);
      EXPECT_LE(problem->support_violation(test::knots_of(plan)), 1e-7);
      EXPECT_LE(plan.diagnostics.constraint_violation, 1e-7);
      // Lift-off (the ZMP's entry into the support sole) no later than the first single sample.
      if (plan.command.foot != StepFoot::Stay) {
        EXPECT_LE(plan.lift_off_time, problem->first_single_sample * problem->basis.h / kSamplesPerSegment + 1e-12);
      }
    }
  }
}

TEST_P(SplinePlanner, KeepsTheMarginBetweenTheSamplesUpToWhatItDeclares) {
  // Against the region the formulation imposes, shrunk by the margin, every 0.1 ms: the cubic may
  // bulge across a shrunk edge between two samples by at most the declared between_samples.
  const ZmpConstraintTrait& trait = *test::planner_traits(GetParam()).zmp_constraint;
  ASSERT_EQ(trait.margin, options_.support_margin);
  double worst = std::numeric_limits<double>::infinity();
  for (const PlanRun& run : scenario_runs(GetParam())) {
    for (std::size_t k = 0; k < run.plans.size(); ++k) {
      const IntervalPlan& plan = run.plans[k];
      const auto problem = test::problem_of(plan, options_);
      const double slack = test::least_margin_slack(plan, *problem, options_.support_margin);
      EXPECT_GE(slack, -trait.between_samples) << run.plans.size() << " intervals, interval " << k;
      worst = std::min(worst, slack);
      // zmp(T) is a sample: the interval ends the full margin inside its region.
      const double end = test::formulation_region(plan, *problem, plan.T).signed_distance(plan.sample(plan.T).zmp);
      EXPECT_GE(end, options_.support_margin - 1e-7) << "interval " << k;
    }
  }
  RecordProperty("least_margin_slack_m", std::to_string(worst));
  std::cout << GetParam() << ": least margin slack between samples " << worst << " m\n";
}

TEST_P(SplinePlanner, MeetsTheInitialStateAndSolvesTheModel) {
  for (const IntervalPlan& plan : test::plan_walk(GetParam(), test::forward_walk())) {
    for (std::size_t a = 0; a < 2; ++a) {
      const AxisPlan& axis = plan.axes[a];
      const AxisSample start = axis.trajectory.evaluate(0.0);
      EXPECT_NEAR(start.position, axis.problem.initial.position, 1e-15);
      EXPECT_NEAR(start.velocity, axis.problem.initial.velocity, 1e-14);
      const auto reached = test::integrate_lipm(axis.trajectory, axis.problem.initial.position,
                                                axis.problem.initial.velocity, 2000);
      EXPECT_NEAR(reached.position, axis.planned.com_end, 1e-9);
      EXPECT_NEAR(reached.velocity, axis.planned.velocity_end, 1e-9);
      // Pieces chain continuously: each starts where the previous one ends.
      const auto& pieces = axis.trajectory.pieces();
      ASSERT_EQ(pieces.size(), static_cast<std::size_t>(kSplineSegments));
      for (std::size_t k = 1; k < pieces.size(); ++k) {
        const AxisSample end = evaluate_piece(pieces[k - 1], plan.omega, pieces[k].t0 - pieces[k - 1].t0);
        const AxisSample begin = evaluate_piece(pieces[k], plan.omega, 0.0);
        EXPECT_NEAR(begin.position, end.position, 1e-15);
        EXPECT_NEAR(begin.velocity, end.velocity, 1e-14);
        EXPECT_NEAR(begin.zmp, end.zmp, 1e-14);  // the spline is continuous
      }
    }
  }
}

TEST_P(SplinePlanner, ReachesTheGoalsOfTheWalkAndStops) {
  const std::vector<IntervalPlan> plans = test::plan_walk(GetParam(), test::forward_walk());
  for (std::size_t k = 0; k + 3 < plans.size(); ++k) {  // the steps: goal terms met to a few mm
    for (std::size_t a = 0; a < 2; ++a) {
      EXPECT_NEAR(plans[k].axes[a].planned.com_end, plans[k].axes[a].problem.desired.com_end, 0.005) << k;
    }
  }
  const PlannerState end = plans.back().end_state();
  EXPECT_NEAR(end.com.position.x(), 0.20, 0.002);
  EXPECT_NEAR(end.com.position.y(), 0.0, 0.002);
  EXPECT_LT(end.com.velocity.head<2>().norm(), 0.005);
}

TEST_P(SplinePlanner, IsDeterministic) {
  const std::vector<IntervalPlan> first = test::plan_walk(GetParam(), test::forward_walk());
  const std::vector<IntervalPlan> second = test::plan_walk(GetParam(), test::forward_walk());
  for (std::size_t k = 0; k < first.size(); ++k) EXPECT_EQ(test::knots_of(first[k]), test::knots_of(second[k]));
}

TEST_P(SplinePlanner, ReportsTheIterationLimit) {
  PlannerSettings settings = test::robot_planner_settings();
  settings.solver.max_iterations = 1;
  const auto planner = default_registries().planners.create(GetParam(), settings);
  auto ws = planner->make_workspace();
  const auto commands = test::forward_walk();
  IntervalPlan plan;
  planner->plan({test::standing_start(), commands}, *ws, plan);  // finite, so no NumericalError
  EXPECT_EQ(plan.diagnostics.status, SolveStatus::IterationLimit) << plan.diagnostics.detail;
}

TEST_P(SplinePlanner, AgreesWithIpoptOnTheirCommonProblem) {
  // Interval by interval from the same reached state: the same strictly convex QP, two solvers.
  // Measured on the forward walk: nlp-nlopt 7.6e-8 m, nlp-qp and nls-ceres 2.9e-8 m (Ipopt's own
  // distance from the exact optimum; its objective scaling matters: unscaled, Ipopt and NLopt
  // differed by 2e-6 m).
  if (GetParam() == "nlp-ipopt") GTEST_SKIP() << "the reference";
  PEDILAB_SKIP_UNLESS_PLANNER_BUILT("nlp-ipopt");
  const std::vector<IntervalPlan> ipopt = test::plan_walk("nlp-ipopt", test::forward_walk());
  const auto planner = default_registries().planners.create(GetParam(), test::robot_planner_settings());
  auto ws = planner->make_workspace();
  const auto commands = test::forward_walk();
  double largest = 0.0;
  for (std::size_t k = 0; k < ipopt.size(); ++k) {
    IntervalPlan plan;
    planner->plan({ipopt[k].start, std::span(commands).subspan(k)}, *ws, plan);
    ASSERT_EQ(plan.diagnostics.status, SolveStatus::Solved) << k;
    const double gap = (test::knots_of(plan) - test::knots_of(ipopt[k])).cwiseAbs().maxCoeff();
    EXPECT_LT(gap, 2e-7) << k;
    largest = std::max(largest, gap);
    for (std::size_t a = 0; a < 2; ++a) {
      EXPECT_NEAR(plan.axes[a].planned.com_end, ipopt[k].axes[a].planned.com_end, 1e-7) << k;
      EXPECT_NEAR(plan.axes[a].planned.velocity_end, ipopt[k].axes[a].planned.velocity_end, 1e-6) << k;
    }
  }
  std::cout << GetParam() << ": largest knot difference from nlp-ipopt " << largest << " m\n";
}

TEST(SplinePlanners, TheActiveSetAndTheAugmentedLagrangianFindTheSameOptimum) {
  // nlp-qp stops at the exact active-set optimum (rows to 1e-9 m), nls-ceres when its rows hold to
  // 1e-9 m with converged multipliers: the two meet far closer than either meets Ipopt (measured
  // 2e-13 m on the forward walk).
  PEDILAB_SKIP_UNLESS_PLANNER_BUILT("nls-ceres");
  const std::vector<IntervalPlan> qp = test::plan_walk("nlp-qp", test::forward_walk());
  const auto ceres = default_registries().planners.create("nls-ceres", test::robot_planner_settings());
  auto ws = ceres->make_workspace();
  const auto commands = test::forward_walk();
  for (std::size_t k = 0; k < qp.size(); ++k) {
    IntervalPlan plan;
    ceres->plan({qp[k].start, std::span(commands).subspan(k)}, *ws, plan);
    ASSERT_EQ(plan.diagnostics.status, SolveStatus::Solved) << k;
    EXPECT_LT((test::knots_of(plan) - test::knots_of(qp[k])).cwiseAbs().maxCoeff(), 1e-10) << k;
  }
}

INSTANTIATE_TEST_SUITE_P(Registry, SplinePlanner, ::testing::ValuesIn(test::spline_planners()),
                         [](const auto& param_info) { return test::test_name(param_info.param); });

}  // namespace
}  // namespace pedilab

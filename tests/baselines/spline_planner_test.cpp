// nlp-ipopt, nlp-nlopt and nls-ceres: their constraints hold at the samples, the initial state is
// met exactly, the trajectory solves the LIPM, the two NLP solvers agree on their common problem
// and Ceres agrees with them where no bound is active; statuses are reported.
#include <gtest/gtest.h>

#include <cmath>
#include <memory>

#include "baselines/spline/spline_zmp_problem.hpp"
#include "core/planning/plan_sequence.hpp"
#include "experiments/registry/default_registries.hpp"
#include "tests/baselines/forward_walk.hpp"
#include "tests/support/lipm_integration.hpp"
#include "tests/support/robot_settings.hpp"

namespace pedilab {
namespace {

std::vector<IntervalPlan> walk(const char* planner_name, const PlannerSettings& settings = test::robot_planner_settings()) {
  const auto planner = default_registries().planners.create(planner_name, settings);
  auto ws = planner->make_workspace();
  std::vector<IntervalPlan> plans;
  plan_sequence(*planner, *ws, test::standing_start(), test::forward_walk(), plans);
  return plans;
}

// The knots a plan's trajectory went through: each piece starts at one, the last is zmp(T).
SplineVariables knots_of(const IntervalPlan& plan) {
  SplineVariables p;
  for (int a = 0; a < 2; ++a) {
    const auto& pieces = plan.axes[static_cast<std::size_t>(a)].trajectory.pieces();
    EXPECT_EQ(pieces.size(), static_cast<std::size_t>(kSplineSegments));
    for (int k = 0; k < kSplineSegments; ++k) p(a * kSplineKnots + k) = pieces[static_cast<std::size_t>(k)].zmp_poly[0];
    p(a * kSplineKnots + kSplineSegments) = plan.axes[static_cast<std::size_t>(a)].planned.zmp_end;
  }
  return p;
}

std::unique_ptr<SplineZmpProblem> problem_of(const IntervalPlan& plan) {
  auto problem = std::make_unique<SplineZmpProblem>();
  pose_spline_problem(plan, test::robot_planner_settings().sole, SplineZmpOptions{}, *problem);
  return problem;
}

class SplinePlanner : public ::testing::TestWithParam<const char*> {};

TEST_P(SplinePlanner, ConstraintsHoldAtTheSamplesAndTheZmpStaysInTheSupportRegion) {
  const bool bounds_only = std::string(GetParam()) == "nls-ceres";
  const PlannerSettings& settings = test::robot_planner_settings();
  for (const IntervalPlan& plan : walk(GetParam())) {
    ASSERT_EQ(plan.diagnostics.status, SolveStatus::Solved) << plan.diagnostics.detail;
    EXPECT_TRUE(plan.diagnostics.zmp_entered_support);
    const auto problem = problem_of(plan);
    // Lift-off no later than the first single-support sample (Ceres: knot).
    const int first_single = static_cast<int>(std::ceil(SplineZmpOptions{}.single_support_share *
                                                        (kSupportSamples - 1) - 1e-9));
    const int first_bounded = bounds_only ? (first_single + kSamplesPerSegment - 1) / kSamplesPerSegment * kSamplesPerSegment
                                          : first_single;
    EXPECT_LE(plan.lift_off_time, first_bounded * problem->basis.h / kSamplesPerSegment + 1e-12);
    const SplineVariables p = knots_of(plan);
    // Its own constraints: the support rows at 33 samples, or (Ceres) the knot bounds.
    EXPECT_LE(bounds_only ? problem->bound_violation(p) : problem->support_violation(p), 1e-7);
    EXPECT_LE(plan.diagnostics.constraint_violation, 1e-7);
    // What the whole-body checker sees, densely (the region switches at lift-off): between the
    // samples the spline may cross an edge slightly; between Ceres' knots (88 ms apart) more.
    double worst = 0.0;
    for (int i = 0; i <= 1400; ++i) {
      const double t = plan.T * i / 1400.0;
      worst = std::min(worst, plan.support_region(t, settings.sole).signed_distance(plan.sample(t).zmp));
    }
    EXPECT_GE(worst, bounds_only ? -0.004 : -0.0005) << GetParam();
  }
}

TEST_P(SplinePlanner, MeetsTheInitialStateAndSolvesTheModel) {
  for (const IntervalPlan& plan : walk(GetParam())) {
    for (std::size_t a = 0; a < 2; ++a) {
      const AxisPlan& axis = plan.axes[a];
      const AxisSample start = axis.trajectory.evaluate(0.0);
      EXPECT_NEAR(start.position, axis.problem.initial.position, 1e-15);
      EXPECT_NEAR(start.velocity, axis.problem.initial.velocity, 1e-15);
      const auto reached = test::integrate_lipm(axis.trajectory, axis.problem.initial.position,
                                                axis.problem.initial.velocity, 2000);
      EXPECT_NEAR(reached.position, axis.planned.com_end, 1e-9);
      EXPECT_NEAR(reached.velocity, axis.planned.velocity_end, 1e-9);
      // Pieces chain continuously: each starts where the previous one ends.
      const auto& pieces = axis.trajectory.pieces();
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
  const std::vector<IntervalPlan> plans = walk(GetParam());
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
  const std::vector<IntervalPlan> first = walk(GetParam());
  const std::vector<IntervalPlan> second = walk(GetParam());
  for (std::size_t k = 0; k < first.size(); ++k) EXPECT_EQ(knots_of(first[k]), knots_of(second[k]));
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

INSTANTIATE_TEST_SUITE_P(Baselines, SplinePlanner, ::testing::Values("nlp-ipopt", "nlp-nlopt", "nls-ceres"),
                         [](const auto& param_info) {
                           std::string name = param_info.param;
                           std::erase(name, '-');
                           return name;
                         });

TEST(SplinePlanners, IpoptAndNloptAgreeOnTheirCommonProblem) {
  // Interval by interval from the same reached state: the same strictly convex QP, two solvers.
  const std::vector<IntervalPlan> ipopt = walk("nlp-ipopt");
  const auto nlopt = default_registries().planners.create("nlp-nlopt", test::robot_planner_settings());
  auto ws = nlopt->make_workspace();
  const auto commands = test::forward_walk();
  for (std::size_t k = 0; k < ipopt.size(); ++k) {
    IntervalPlan plan;
    nlopt->plan({ipopt[k].start, std::span(commands).subspan(k)}, *ws, plan);
    ASSERT_EQ(plan.diagnostics.status, SolveStatus::Solved);
    // Measured 2e-8 m (Ipopt's objective scaling matters: unscaled they differed by 2e-6 m).
    EXPECT_LT((knots_of(plan) - knots_of(ipopt[k])).cwiseAbs().maxCoeff(), 1e-7) << k;
    for (std::size_t a = 0; a < 2; ++a) {
      EXPECT_NEAR(plan.axes[a].planned.com_end, ipopt[k].axes[a].planned.com_end, 1e-7) << k;
      EXPECT_NEAR(plan.axes[a].planned.velocity_end, ipopt[k].axes[a].planned.velocity_end, 1e-6) << k;
    }
  }
}

TEST(SplinePlanners, AllThreeAgreeWhereNoConstraintIsActive) {
  // Standing, a 1 cm COM shift: the ZMP stays well inside the hull, so Ceres' knot bounds and the
  // NLPs' support rows are all inactive and the three solve the same least squares.
  PlannerState standing = test::standing_start();
  const std::vector<StepCommand> shift = {test::walk_command(StepFoot::Stay, 0.01, 0.004)};
  std::vector<SplineVariables> knots;
  for (const char* name : {"nlp-ipopt", "nlp-nlopt", "nls-ceres"}) {
    const auto planner = default_registries().planners.create(name, test::robot_planner_settings());
    auto ws = planner->make_workspace();
    IntervalPlan plan;
    planner->plan({standing, shift}, *ws, plan);
    ASSERT_EQ(plan.diagnostics.status, SolveStatus::Solved) << name;
    const auto problem = problem_of(plan);
    const SplineVariables p = knots_of(plan);
    // The premise: every constraint has at least 5 mm of slack.
    for (int i = 0; i < problem->support_rows; ++i) {
      EXPECT_LT(problem->support_matrix.row(i).dot(p) - problem->support_bound(i), -0.005) << name;
    }
    EXPECT_GT((p - problem->lower).minCoeff(), 0.005);
    EXPECT_GT((problem->upper - p).minCoeff(), 0.005);
    knots.push_back(p);
  }
  EXPECT_LT((knots[0] - knots[1]).cwiseAbs().maxCoeff(), 1e-7);
  EXPECT_LT((knots[0] - knots[2]).cwiseAbs().maxCoeff(), 1e-7);
}

TEST(SplineZmpProblem, ItsLinearEndStateMatchesTheChainedTrajectory) {
  // The affine map [x(T), v(T)] = free + gain p the cost is built on, against the trajectory the
  // planner outputs for arbitrary knots.
  const auto commands = test::forward_walk();
  const auto planner = default_registries().planners.create("nls-ceres", test::robot_planner_settings());
  auto ws = planner->make_workspace();
  IntervalPlan plan;
  planner->plan({test::standing_start(), commands}, *ws, plan);
  auto problem = problem_of(plan);
  SplineVariables p = SplineVariables::LinSpaced(-0.05, 0.07);
  write_spline_trajectories(*problem, p, plan);
  for (std::size_t a = 0; a < 2; ++a) {
    const KnotValues knots = p.segment<kSplineKnots>(static_cast<int>(a) * kSplineKnots);
    const Eigen::Vector2d end = problem->axes[a].free_end + problem->axes[a].end_gain * knots;
    EXPECT_NEAR(end(0), plan.axes[a].planned.com_end, 1e-12);
    EXPECT_NEAR(end(1), plan.axes[a].planned.velocity_end, 1e-11);
    EXPECT_EQ(plan.axes[a].planned.zmp_start, knots(0));
    EXPECT_NEAR(plan.axes[a].planned.zmp_end, knots(kSplineKnots - 1), 1e-15);
  }
  // The spline interpolates its knots and has zero curvature at both ends.
  for (int a = 0; a < 2; ++a) {
    for (int k = 0; k < kSplineKnots; ++k) {
      EXPECT_NEAR(plan.axes[static_cast<std::size_t>(a)].trajectory.zmp(k * problem->basis.h), p(a * kSplineKnots + k), 1e-14);
    }
    const auto& pieces = plan.axes[static_cast<std::size_t>(a)].trajectory.pieces();
    EXPECT_NEAR(pieces.front().zmp_poly[2], 0.0, 1e-12);
    const auto& last = pieces.back().zmp_poly;
    EXPECT_NEAR(2.0 * last[2] + 6.0 * last[3] * problem->basis.h, 0.0, 1e-9);
  }
}

}  // namespace
}  // namespace pedilab

// Every spline-ZMP planner on a long walk that drifts sideways (data/walk-lateral-drift.yaml, 17
// intervals ending 1.2 m ahead and 7.5 cm to the right; issue 23): every interval solved, at the
// optimum nlp-qp's active set finds, and the same walk planned 10 m away gives the same plan moved
// by 10 m. nlp-ipopt stopped at steps[11] of this walk (Search_Direction_Becomes_Too_Small) while
// its variables were the knots in world coordinates (see baselines/ipopt/ipopt_spline_backend.cpp).
#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <iostream>
#include <span>

#include "experiments/scenario/scenario.hpp"
#include "tests/baselines/spline_cases.hpp"

namespace pedilab {
namespace {

Scenario drift_walk() {
  return load_scenario(std::filesystem::path(PEDILAB_SOURCE_DIR) / "tests" / "baselines" / "data" /
                       "walk-lateral-drift.yaml");
}

// The scenario moved by `offset` on the floor: feet, COM and every target.
Scenario moved(Scenario s, const Eigen::Vector2d& offset) {
  s.initial.feet.left.head<2>() += offset;
  s.initial.feet.right.head<2>() += offset;
  s.initial.com.position.head<2>() += offset;
  for (StepCommand& c : s.steps) c.target.head<2>() += offset;
  return s;
}

std::vector<IntervalPlan> plan_scenario(const std::string& planner, const Scenario& s) {
  return test::plan_walk(planner, s.steps, s.initial);
}

void expect_every_interval_solved(const std::vector<IntervalPlan>& plans, std::size_t intervals) {
  ASSERT_EQ(plans.size(), intervals);
  for (std::size_t k = 0; k < plans.size(); ++k) {
    EXPECT_EQ(plans[k].diagnostics.status, SolveStatus::Solved)
        << "steps[" << k << "]: " << to_string(plans[k].diagnostics.status) << ": " << plans[k].diagnostics.detail;
  }
}

class SplineDriftWalk : public ::testing::TestWithParam<std::string> {};

TEST_P(SplineDriftWalk, SolvesEveryIntervalAtTheQpOptimum) {
  // Interval by interval from the planner's own reached state, nlp-qp solves the same strictly
  // convex QP to its exact active-set optimum (rows to 1e-9 m). Ipopt and NLopt stop with rows
  // violated by up to 1e-8 m (Ipopt relaxes every row by bound_relax_factor 1e-8 m, NLopt's
  // constraint tolerance is 1e-8 m): boundary values (ZMP ends, COM end, v(T) / w) within 10x
  // that, 1e-7 m; knots, which a row at a sample between two knots moves more, within the family's
  // 2e-7 m (spline_planner_test.cpp); the walk's end COM within 1e-8 m. Measured from nlp-qp:
  // boundary values nlp-ipopt 5.3e-9 m, nlp-nlopt 2.8e-8 m, nls-ceres 6.2e-13 m; knots 2.9e-8,
  // 1.5e-7 and 2.8e-12 m; end COM 2.1e-10, 2.8e-10 and 1.5e-14 m.
  const Scenario walk = drift_walk();
  const std::vector<IntervalPlan> plans = plan_scenario(GetParam(), walk);
  expect_every_interval_solved(plans, walk.steps.size());
  const auto qp = default_registries().planners.create("nlp-qp", test::robot_planner_settings());
  auto ws = qp->make_workspace();
  double largest_knot = 0.0, largest_boundary = 0.0;
  for (std::size_t k = 0; k < plans.size(); ++k) {
    IntervalPlan reference;
    qp->plan({plans[k].start, std::span(walk.steps).subspan(k)}, *ws, reference);
    ASSERT_EQ(reference.diagnostics.status, SolveStatus::Solved) << k;
    const double knot_gap = (test::knots_of(plans[k]) - test::knots_of(reference)).cwiseAbs().maxCoeff();
    EXPECT_LT(knot_gap, 2e-7) << "steps[" << k << "]";
    largest_knot = std::max(largest_knot, knot_gap);
    for (std::size_t a = 0; a < 2; ++a) {
      const BoundaryValues& p = plans[k].axes[a].planned;
      const BoundaryValues& r = reference.axes[a].planned;
      const double boundary_gap = std::max({std::abs(p.zmp_start - r.zmp_start), std::abs(p.zmp_end - r.zmp_end),
                                            std::abs(p.com_end - r.com_end),
                                            std::abs(p.velocity_end - r.velocity_end) / plans[k].omega});
      EXPECT_LT(boundary_gap, 1e-7) << "steps[" << k << "] axis " << a;
      largest_boundary = std::max(largest_boundary, boundary_gap);
    }
  }
  const PlannerState end = plans.back().end_state();
  const PlannerState qp_end = plan_scenario("nlp-qp", walk).back().end_state();
  const double end_gap = (end.com.position - qp_end.com.position).head<2>().norm();
  EXPECT_LT(end_gap, 1e-8);
  std::cout << GetParam() << ": from nlp-qp, boundary values " << largest_boundary << " m, knots " << largest_knot
            << " m, the walk's end COM " << end_gap << " m\n";
}

TEST_P(SplineDriftWalk, PlansTheSameWalkTenMetresAway) {
  // The LIPM and the support region are invariant under a translation of the floor: so must the
  // plan be, to the solvers' agreement above. Measured: nlp-ipopt 5.6e-13 m, nlp-qp 3.0e-11 m,
  // nls-ceres 4.1e-13 m, nlp-nlopt 1.4e-7 m (where its stopping tolerances leave it). Posed in
  // world coordinates, Ipopt converged on none of the 17 intervals 10 m away.
  const Eigen::Vector2d offset(10.0, 10.0);
  const Scenario walk = drift_walk();
  const std::vector<IntervalPlan> here = plan_scenario(GetParam(), walk);
  const std::vector<IntervalPlan> there = plan_scenario(GetParam(), moved(walk, offset));
  expect_every_interval_solved(there, walk.steps.size());
  double largest = 0.0;
  for (std::size_t k = 0; k < here.size(); ++k) {
    SplineVariables shift;
    shift << KnotValues::Constant(offset.x()), KnotValues::Constant(offset.y());
    const double gap = (test::knots_of(there[k]) - shift - test::knots_of(here[k])).cwiseAbs().maxCoeff();
    EXPECT_LT(gap, 2e-7) << "steps[" << k << "]";
    largest = std::max(largest, gap);
  }
  std::cout << GetParam() << ": largest knot gap 10 m away " << largest << " m\n";
}

INSTANTIATE_TEST_SUITE_P(Registry, SplineDriftWalk, ::testing::ValuesIn(test::spline_planners()),
                         [](const auto& param_info) { return test::test_name(param_info.param); });

}  // namespace
}  // namespace pedilab

// qp-box: the active-set QP over rows on the ZMP ends (equals the relaxed QP when no row is active,
// respects its rows, satisfies the KKT conditions and beats every other active set) and the
// planner built on it (the ZMP inside the support region where the paper's planner leaves it).
#include <gtest/gtest.h>

#include <Eigen/QR>

#include "baselines/qp/box_qp.hpp"
#include "baselines/qp/box_qp_planner.hpp"
#include "core/metrics/plan_metrics.hpp"
#include "core/planning/plan_sequence.hpp"
#include "experiments/plan/plan_runner.hpp"
#include "experiments/registry/default_registries.hpp"
#include "planners/bcr/bcr_solver.hpp"
#include "tests/baselines/forward_walk.hpp"
#include "tests/support/random_problems.hpp"
#include "tests/support/reference_relaxed.hpp"
#include "tests/support/robot_settings.hpp"
#include "tests/support/scenarios.hpp"

namespace pedilab {
namespace {

// Boxes around random centres a few cm wide on each end, sometimes an entry row (the ZMP of (10)
// at some time inside the end's box; the boxes then overlap, as the planner's do, so the rows are
// feasible): sometimes holding the relaxed QP's ends, often not.
ZmpEndConstraints random_rows(test::ProblemGenerator& gen, bool entry) {
  const double h0 = gen.uniform(0.005, 0.05), h1 = gen.uniform(0.005, 0.05);
  const double c1 = gen.uniform(-0.08, 0.08);
  const double c0 = entry ? c1 + 0.9 * gen.uniform(-(h0 + h1), h0 + h1) : gen.uniform(-0.08, 0.08);
  ZmpEndConstraints rows;
  rows.add({1.0, 0.0}, {c0 - h0, c0 + h0});
  rows.add({0.0, 1.0}, {c1 - h1, c1 + h1});
  if (entry) {
    const double E = gen.uniform(0.05, 0.8);
    rows.add({E, 1.0 - E}, {c1 - h1, c1 + h1});
  }
  return rows;
}

double row_value(const ZmpEndConstraints& rows, int i, const Eigen::Vector4d& xi) {
  return rows.rows[static_cast<std::size_t>(i)].coefficients.dot(xi.head<2>());
}

bool rows_hold(const ZmpEndConstraints& rows, const Eigen::Vector4d& xi, double slack) {
  for (int i = 0; i < rows.count; ++i) {
    const Range& r = rows.rows[static_cast<std::size_t>(i)].range;
    const double v = row_value(rows, i, xi);
    if (v < r.lower - slack || v > r.upper + slack) return false;
  }
  return true;
}

TEST(BoxQp, EqualsTheRelaxedQpWhenNoRowIsActive) {
  test::ProblemGenerator gen(11);
  for (int i = 0; i < 300; ++i) {
    const IntervalProblem p = gen.next(i % 4 == 0 ? 1.0 : gen.uniform(0.2, 3.0));
    RelaxedProblem r;
    pose_relaxed_problem(p, r);
    IntervalSolution b;
    solve_bcr(p, b);
    // Rows that hold the relaxed QP's ends strictly inside.
    ZmpEndConstraints rows;
    rows.add({1.0, 0.0}, {b.boundary.zmp_start - 0.01, b.boundary.zmp_start + 0.02});
    rows.add({0.0, 1.0}, {b.boundary.zmp_end - 0.02, b.boundary.zmp_end + 0.01});
    rows.add({0.3, 0.7}, {0.3 * b.boundary.zmp_start + 0.7 * b.boundary.zmp_end - 0.01,
                          0.3 * b.boundary.zmp_start + 0.7 * b.boundary.zmp_end + 0.01});
    BoxQpResult result;
    solve_box_qp(r, rows, 50, result);
    ASSERT_EQ(result.status, SolveStatus::Solved);
    for (const BoundSide side : result.active) EXPECT_EQ(side, BoundSide::Free);
    EXPECT_LT(test::relative_error(result.xi(0), b.boundary.zmp_start), 1e-9) << i;
    EXPECT_LT(test::relative_error(result.xi(1), b.boundary.zmp_end), 1e-9) << i;
    EXPECT_LT(test::relative_error(result.xi(2), b.boundary.com_end), 1e-9) << i;
    EXPECT_LT(test::relative_error(result.xi(3) * p.omega, b.boundary.velocity_end), 1e-9) << i;
  }
}

TEST(BoxQp, RespectsItsRowsAndMeetsTheKktConditions) {
  test::ProblemGenerator gen(12);
  int active_cases = 0, two_active = 0, entry_active = 0;
  for (int i = 0; i < 600; ++i) {
    const IntervalProblem p = gen.next();
    RelaxedProblem r;
    pose_relaxed_problem(p, r);
    const ZmpEndConstraints rows = random_rows(gen, i % 2 == 0);
    BoxQpResult result;
    solve_box_qp(r, rows, 50, result);
    ASSERT_EQ(result.status, SolveStatus::Solved) << i;
    const Eigen::Vector4d& xi = result.xi;
    const double scale = 1.0 + xi.cwiseAbs().maxCoeff() * r.D.cwiseAbs().maxCoeff();
    // Primal feasibility (relative to the size of the goal state the rows force).
    EXPECT_LT(constraint_residual(r, xi).cwiseAbs().maxCoeff(), 1e-14 * scale) << i;
    EXPECT_TRUE(rows_hold(rows, xi, 1e-14 * scale)) << i;
    // Stationarity, recomputed here: grad f = D^T nu + sum_i mu_i s_i [a_i, 0, 0] over the active
    // rows, by least squares; mu >= 0 and complementarity (free rows strictly inside).
    const Eigen::Vector4d grad = (xi - r.xi_desired).cwiseQuotient(r.q);
    Eigen::Matrix<double, 4, 4> G = Eigen::Matrix<double, 4, 4>::Zero();
    G.leftCols<2>() = r.D.transpose();
    int columns = 2;
    for (int k = 0; k < rows.count; ++k) {
      const Range& range = rows.rows[static_cast<std::size_t>(k)].range;
      const double v = row_value(rows, k, xi);
      const BoundSide side = result.active[static_cast<std::size_t>(k)];
      if (side == BoundSide::Free) {
        EXPECT_TRUE(v >= range.lower && v <= range.upper) << i;
        continue;
      }
      EXPECT_NEAR(v, side == BoundSide::Lower ? range.lower : range.upper, 1e-14 * scale) << i;
      ASSERT_LT(columns, 4) << "more than two active rows, case " << i;
      const double sign = side == BoundSide::Lower ? 1.0 : -1.0;
      G.block<2, 1>(0, columns++) = sign * rows.rows[static_cast<std::size_t>(k)].coefficients;
      entry_active += k == 2;
    }
    const Eigen::MatrixXd A = G.leftCols(columns);
    const Eigen::VectorXd multipliers = A.colPivHouseholderQr().solve(grad);
    EXPECT_LT((A * multipliers - grad).cwiseAbs().maxCoeff(), 1e-9 * (1.0 + grad.cwiseAbs().maxCoeff())) << i;
    int column = 2;
    for (int k = 0; k < rows.count; ++k) {
      if (result.active[static_cast<std::size_t>(k)] == BoundSide::Free) continue;
      EXPECT_GE(multipliers(column), -1e-9 * (1.0 + grad.cwiseAbs().maxCoeff())) << "negative multiplier, case " << i;
      EXPECT_NEAR(multipliers(column), result.mu[static_cast<std::size_t>(k)], 1e-7 * (1.0 + std::abs(multipliers(column))));
      ++column;
    }
    active_cases += columns > 2;
    two_active += columns == 4;
  }
  EXPECT_GT(active_cases, 150) << "too few cases exercise the active set";
  EXPECT_GT(two_active, 20) << "too few cases with two active rows";
  EXPECT_GT(entry_active, 10) << "too few cases with the entry row active";
}

TEST(BoxQp, NoOtherActiveSetGivesAFeasibleCheaperPoint) {
  // Optimality by enumeration: every choice of at most two rows held at one of their limits whose
  // equality QP satisfies all rows costs at least as much as the active-set answer.
  test::ProblemGenerator gen(13);
  for (int i = 0; i < 200; ++i) {
    const IntervalProblem p = gen.next();
    RelaxedProblem r;
    pose_relaxed_problem(p, r);
    const ZmpEndConstraints rows = random_rows(gen, i % 2 == 0);
    BoxQpResult result;
    solve_box_qp(r, rows, 50, result);
    ASSERT_EQ(result.status, SolveStatus::Solved);
    const double best = relaxed_cost(r, result.xi);
    const double scale = 1.0 + result.xi.cwiseAbs().maxCoeff() * r.D.cwiseAbs().maxCoeff();
    // Choices: (row, side) for up to two distinct rows; side 0 = lower, 1 = upper.
    for (int first = -1; first < 2 * rows.count; ++first) {
      for (int second = first + 1; second < 2 * rows.count; ++second) {
        if (first >= 0 && first / 2 == second / 2) continue;
        ZmpEndConstraints held;
        for (const int choice : {first, second}) {
          if (choice < 0) continue;
          const ZmpEndRow& row = rows.rows[static_cast<std::size_t>(choice / 2)];
          const double limit = choice % 2 == 0 ? row.range.lower : row.range.upper;
          held.add(row.coefficients, {limit, limit});
        }
        BoxQpResult vertex;
        solve_box_qp(r, held, 50, vertex);
        if (vertex.status == SolveStatus::Solved && rows_hold(rows, vertex.xi, 1e-14 * scale)) {
          EXPECT_GE(relaxed_cost(r, vertex.xi), best * (1.0 - 1e-9) - 1e-18) << i;
        }
      }
    }
  }
}

TEST(BoxQp, ReportsTheIterationLimit) {
  test::ProblemGenerator gen(14);
  int limited = 0;
  for (int i = 0; i < 100; ++i) {
    RelaxedProblem r;
    pose_relaxed_problem(gen.next(), r);
    BoxQpResult result;
    solve_box_qp(r, random_rows(gen, true), 1, result);
    if (result.status == SolveStatus::IterationLimit) ++limited;
    EXPECT_NE(result.status, SolveStatus::NumericalFailure);
  }
  EXPECT_GT(limited, 0);
}

TEST(BoxQp, ReportsRowsThatAdmitNoEnds) {
  test::ProblemGenerator gen(15);
  RelaxedProblem r;
  pose_relaxed_problem(gen.next(), r);
  ZmpEndConstraints rows;
  rows.add({1.0, 0.0}, {0.0, 0.01});
  rows.add({0.0, 1.0}, {0.0, 0.01});
  rows.add({0.5, 0.5}, {0.05, 0.06});  // the midpoint of two ends in [0, 0.01] cannot be 0.05
  BoxQpResult result;
  solve_box_qp(r, rows, 50, result);
  EXPECT_EQ(result.status, SolveStatus::Infeasible);
}

// A standing sideways push: the COM already moves at `speed` to the left when the left foot is
// to step out; the paper's planner relaxes the ZMP end beyond the right sole to brake.
std::vector<StepCommand> push_recovery() {
  return {test::walk_command(StepFoot::Left, 0.0, 0.15)};
}

PlannerState pushed_state(double speed = 0.25) {
  PlannerState s = test::standing_start();
  s.com.velocity = {0.0, speed, 0.0};
  return s;
}

TEST(BoxQpPlanner, KeepsTheZmpEndsInTheSupportRegionWhereTheRelaxedQpLeavesIt) {
  const PlannerSettings& settings = test::robot_planner_settings();
  const auto commands = push_recovery();
  IntervalPlan relaxed, boxed;
  {
    const auto bcr = default_registries().planners.create("bcr", settings);
    auto ws = bcr->make_workspace();
    bcr->plan({pushed_state(), commands}, *ws, relaxed);
  }
  const auto planner = default_registries().planners.create("qp-box", settings);
  auto ws = planner->make_workspace();
  planner->plan({pushed_state(), commands}, *ws, boxed);
  ASSERT_EQ(boxed.diagnostics.status, SolveStatus::Solved) << boxed.diagnostics.detail;
  // The scenario is meaningful: the relaxed QP's ZMP leaves the support region.
  double relaxed_worst = 0.0, boxed_worst = 0.0;
  for (int i = 0; i <= 700; ++i) {
    const double t = relaxed.T * i / 700.0;
    relaxed_worst = std::min(relaxed_worst, relaxed.support_region(t, settings.sole).signed_distance(relaxed.sample(t).zmp));
    boxed_worst = std::min(boxed_worst, boxed.support_region(t, settings.sole).signed_distance(boxed.sample(t).zmp));
  }
  EXPECT_LT(relaxed_worst, -0.002);  // 2.4 mm out
  EXPECT_GE(boxed_worst, -1e-12);
  EXPECT_TRUE(boxed.diagnostics.zmp_entered_support);
  EXPECT_LE(boxed.lift_off_time, BoxQpOptions{}.lift_deadline_share * boxed.T + 1e-12);
  EXPECT_GT(boxed.diagnostics.iterations, 0);  // the active set did work
  // Twice the push cannot be braked from inside the right sole in 0.7 s: the capture point leads
  // the sole's inner edge by 10 cm (0.5 m/s / w = 8.6 cm, plus the 1.2 cm from the COM to the
  // edge), which grows e^{wT} = 58 times; qp-box says it cannot (the old qp-box "solved" it with
  // the capture point metres out).
  planner->plan({pushed_state(0.5), commands}, *ws, boxed);
  EXPECT_EQ(boxed.diagnostics.status, SolveStatus::Infeasible) << describe_outcome(boxed.diagnostics);
}

TEST(BoxQpPlanner, EqualsThePapersPlannerWhenItsZmpStaysInside) {
  // The forward walk of the paper's planner keeps its ZMP ends inside the support region, so no
  // bound is active and qp-box must give the same motion.
  const auto commands = test::forward_walk();
  std::vector<IntervalPlan> reference, boxed;
  const auto bcr = default_registries().planners.create("bcr", test::robot_planner_settings());
  auto bcr_ws = bcr->make_workspace();
  plan_sequence(*bcr, *bcr_ws, test::standing_start(), commands, reference);
  const auto planner = default_registries().planners.create("qp-box", test::robot_planner_settings());
  auto ws = planner->make_workspace();
  plan_sequence(*planner, *ws, test::standing_start(), commands, boxed);
  for (std::size_t k = 0; k < commands.size(); ++k) {
    EXPECT_EQ(boxed[k].diagnostics.iterations, 0) << k;
    for (std::size_t a = 0; a < 2; ++a) {
      const BoundaryValues& got = boxed[k].axes[a].planned;
      const BoundaryValues& want = reference[k].axes[a].planned;
      EXPECT_NEAR(got.zmp_start, want.zmp_start, 1e-9) << k;
      EXPECT_NEAR(got.zmp_end, want.zmp_end, 1e-9) << k;
      EXPECT_NEAR(got.com_end, want.com_end, 1e-9) << k;
      EXPECT_NEAR(got.velocity_end, want.velocity_end, 1e-9) << k;
    }
  }
}

// The case: with the ZMP ends alone held, a 10 mm margin ran the forward walk's COM 165 m
// past its goal, every interval "solved". With the capture point held too, the walks solve with
// goal gaps of millimetres up to 15 mm (measured: walk-forward x 2.2 / 2.2 / 2.3 / 3.6 mm and y
// 5.7 mm, bcr's own; walk-long x 1.9 / 3.8 / 6.9 / 10.1 mm, y 2.3 mm), and the capture point stays
// as near its goal as the relaxed QP's.
TEST(BoxQpPlanner, SolvesTheWalksWithAMarginWithGoalGapsOfMillimetres) {
  const PlannerSettings& settings = test::robot_planner_settings();
  struct Walk {
    const char* scenario;
    double gap_x, gap_y;  // [m] allowed
  };
  for (const Walk& walk : {Walk{"walk-forward", 0.004, 0.006}, Walk{"walk-long", 0.011, 0.003}}) {
    for (double margin : {0.005, 0.008, 0.01, 0.015}) {
      const auto planner = default_registries().planners.create("qp-box", settings, OptionValues({{"margin", margin}}));
      auto ws = planner->make_workspace();
      const PlanRun run = run_plan("qp-box", *planner, *ws, test::shipped_scenario(walk.scenario));
      ASSERT_TRUE(run.unsolved().empty()) << walk.scenario << " margin " << margin << ": "
                                          << describe_outcome(run.plans[static_cast<std::size_t>(run.unsolved().front())].diagnostics);
      const PlanMetrics m = compute_plan_metrics(run.plans, settings.sole);
      EXPECT_LT(m.axes[0].com_goal_gap_max, walk.gap_x) << walk.scenario << " margin " << margin;
      EXPECT_LT(m.axes[1].com_goal_gap_max, walk.gap_y) << walk.scenario << " margin " << margin;
      for (std::size_t k = 0; k < run.plans.size(); ++k) {
        const IntervalPlan& plan = run.plans[k];
        for (std::size_t a = 0; a < 2; ++a) {
          RelaxedProblem relaxed;
          pose_relaxed_problem(plan.axes[a].problem, relaxed);
          BoxQpResult free;
          solve_box_qp(relaxed, ZmpEndConstraints{}, 0, free);
          const BoundaryValues& desired = plan.axes[a].problem.desired;
          const double goal = desired.com_end + desired.velocity_end / plan.omega;
          const BoundaryValues& reached = plan.axes[a].planned;
          EXPECT_LE(std::abs(reached.com_end + reached.velocity_end / plan.omega - goal),
                    std::abs(free.xi(2) + free.xi(3) - goal) + 1e-9)
              << walk.scenario << " margin " << margin << " interval " << k << " axis " << a;
        }
      }
    }
  }
}

// Where the boxes, the lift deadline and the capture point cannot all hold (UT-mu2's 69 mm sole
// at 20-25 mm, the step variation's outward step from 0.5 mm), the interval says so; it never
// solves by letting the COM run.
TEST(BoxQpPlanner, ReportsInfeasibleRatherThanDiverging) {
  const PlannerSettings& settings = test::robot_planner_settings();
  int infeasible = 0;
  for (double margin : {0.005, 0.02, 0.025}) {
    const auto planner = default_registries().planners.create("qp-box", settings, OptionValues({{"margin", margin}}));
    auto ws = planner->make_workspace();
    for (const auto& file : test::shipped_scenarios()) {
      const PlanRun run = run_plan("qp-box", *planner, *ws, load_scenario(file));
      // Up to the first unsolved interval (those after it start from a state no plan reached).
      for (const IntervalPlan& plan : run.plans) {
        if (plan.diagnostics.status == SolveStatus::Solved) continue;
        EXPECT_EQ(plan.diagnostics.status, SolveStatus::Infeasible)
            << file.stem() << " margin " << margin << ": " << describe_outcome(plan.diagnostics);
        EXPECT_NE(std::string(plan.diagnostics.detail).find("capture point"), std::string::npos);
        ++infeasible;
        break;
      }
    }
  }
  EXPECT_GT(infeasible, 0);
}

}  // namespace
}  // namespace pedilab

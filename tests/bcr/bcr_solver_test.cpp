// The paper's closed-form relaxed solver (21)-(22) against an independent long-double reference,
// the ODE of the model, the limits of Appendix III and continuity across beta = 1.
#include <gtest/gtest.h>

#include <cmath>

#include "core/lipm/axis_trajectory.hpp"
#include "core/lipm/relaxed_problem.hpp"
#include "planners/bcr/bcr_solver.hpp"
#include "tests/support/lipm_integration.hpp"
#include "tests/support/paper_interval.hpp"
#include "tests/support/random_problems.hpp"
#include "tests/support/reference_relaxed.hpp"

namespace pedilab {
namespace {

IntervalSolution solve(const IntervalProblem& p) {
  IntervalSolution s;
  solve_bcr(p, s);
  return s;
}

double beta_for_case(int i, test::ProblemGenerator& gen) {
  switch (i % 5) {
    case 0: return 1.0;
    case 1: return gen.uniform(0.2, 0.999);
    case 2: return gen.uniform(1.001, 3.0);
    case 3: return 1.0 + gen.uniform(-1e-3, 1e-3);
    default: return gen.uniform(0.2, 3.0);
  }
}

TEST(BcrSolver, SolvedTrajectoryIntegratesToTheSolvedGoalState) {
  test::ProblemGenerator gen(2024);
  for (int i = 0; i < 300; ++i) {
    const IntervalProblem p = gen.next(beta_for_case(i, gen));
    const IntervalSolution s = solve(p);
    ASSERT_EQ(s.diagnostics.status, SolveStatus::Solved);
    AxisTrajectory trajectory;
    trajectory.set_exponential(p, s);
    const auto reached = test::integrate_lipm(p.omega, p.T, p.initial.position, p.initial.velocity,
                                              [&](double t) { return trajectory.zmp(t); });
    EXPECT_NEAR(reached.position, s.boundary.com_end, 1e-8) << "case " << i << " beta " << p.beta;
    EXPECT_NEAR(reached.velocity, s.boundary.velocity_end, 1e-8) << "case " << i << " beta " << p.beta;
  }
}

TEST(BcrSolver, AgreesWithTheLongDoubleReference) {
  test::ProblemGenerator gen(99);
  for (int i = 0; i < 500; ++i) {
    const IntervalProblem p = gen.next(beta_for_case(i, gen));
    const IntervalSolution s = solve(p);
    const auto r = test::reference_solve(p);
    const double tolerance = std::abs(p.beta - 1.0) > 1e-3 ? 1e-9 : 1e-6;
    EXPECT_LT(test::relative_error(s.boundary.zmp_start, r.xZ0), tolerance) << i;
    EXPECT_LT(test::relative_error(s.boundary.zmp_end, r.xZT), tolerance) << i;
    EXPECT_LT(test::relative_error(s.boundary.com_end, r.xGT), tolerance) << i;
    EXPECT_LT(test::relative_error(s.boundary.velocity_end, r.vT), tolerance) << i;
    if (s.form == SolutionForm::General && p.beta != 1.0) {
      EXPECT_LT(test::relative_error(s.C1, r.C1), tolerance) << i;
      EXPECT_LT(test::relative_error(s.C2, r.C2), tolerance) << i;
    }
  }
}

TEST(BcrSolver, BoundaryValuesAreAccurateRightAtTheBandEdges) {
  // A switch between an ill-conditioned general form and an approximate beta = 1 form would show
  // its worst error here, at the band edge, from both sides.
  // Both forms are exact, so the switch shows no error at all: 1e-12, where the requirement inside
  // |beta - 1| < 1e-3 is 1e-6.
  test::ProblemGenerator gen(5);
  for (int i = 0; i < 200; ++i) {
    const double offset = (i % 2 ? 1.0 : -1.0) * kBeta1Band * (i % 4 < 2 ? 0.999 : 1.001);
    const IntervalProblem p = gen.next(1.0 + offset);
    const IntervalSolution s = solve(p);
    const auto r = test::reference_solve(p);
    for (auto [got, want] : {std::pair{s.boundary.zmp_start, r.xZ0}, {s.boundary.zmp_end, r.xZT},
                             {s.boundary.com_end, r.xGT}, {s.boundary.velocity_end, r.vT}}) {
      EXPECT_LT(test::relative_error(got, want), 1e-12) << "beta - 1 = " << offset;
    }
  }
}

TEST(BcrSolver, MeetsTheInitialStateExactly) {
  test::ProblemGenerator gen(3);
  for (int i = 0; i < 300; ++i) {
    const IntervalProblem p = gen.next(beta_for_case(i, gen));
    const IntervalSolution s = solve(p);
    AxisTrajectory trajectory;
    trajectory.set_exponential(p, s);
    const AxisSample start = trajectory.evaluate(0.0);
    // Exact up to the rounding of the sum C1 + C2 + particular part: a few ulps of its largest
    // term (the general form's terms grow like 1/|beta^2 - 1| near beta = 1).
    const double particular = s.form == SolutionForm::General
                                  ? std::abs(s.boundary.zmp_end - s.boundary.zmp_start) /
                                        std::abs(p.beta * p.beta - 1.0)
                                  : 0.0;
    const double scale = 1.0 + std::abs(s.C1) + std::abs(s.C2) + particular;
    EXPECT_NEAR(start.position, p.initial.position, 4e-16 * scale) << i;
    EXPECT_NEAR(start.velocity, p.initial.velocity, 4e-16 * scale * p.omega) << i;
    EXPECT_NEAR(start.zmp, s.boundary.zmp_start, 1e-16 + 2e-16 * std::abs(s.boundary.zmp_end)) << i;
    // (10) decays toward xZT: at t = T it is xZT + (xZ0 - xZT) e^{-beta w T}.
    const double decay = std::exp(-p.beta * p.omega * p.T);
    EXPECT_NEAR(trajectory.evaluate(p.T).zmp,
                s.boundary.zmp_end + (s.boundary.zmp_start - s.boundary.zmp_end) * decay, 1e-15)
        << i;
  }
}

TEST(BcrSolver, CoefficientsEqualEquation22) {
  test::ProblemGenerator gen(23);
  for (int i = 0; i < 200; ++i) {
    const IntervalProblem p = gen.next(beta_for_case(i, gen));
    const IntervalSolution s = solve(p);
    BoundaryMap map;
    compute_boundary_map(p.omega, p.T, p.beta, map);
    Eigen::Vector4d state;  // [xG0, v0/w, xGT, vT/w]
    state << p.initial.position, p.initial.velocity / p.omega, s.boundary.com_end,
        s.boundary.velocity_end / p.omega;
    const Eigen::Vector2d c22 = map.C_inverse.topRows<2>() * state;
    EXPECT_LT(test::relative_error(s.C1, c22(0)), 1e-9) << i;
    EXPECT_LT(test::relative_error(s.C2, c22(1)), 1e-9) << i;
  }
}

TEST(BcrSolver, SatisfiesTheConstraintOfTheRelaxedProblem) {
  test::ProblemGenerator gen(17);
  for (int i = 0; i < 200; ++i) {
    const IntervalProblem p = gen.next(beta_for_case(i, gen));
    const IntervalSolution s = solve(p);
    // |D xi - s| in metres; the closed form's rounding grows with the weight ratio (up to 1e4
    // in these cases): measured worst 1.7e-12.
    EXPECT_LT(s.diagnostics.constraint_violation, 1e-11) << i;
  }
}

TEST(BcrSolver, IsContinuousAcrossBetaOne) {
  test::ProblemGenerator gen(41);
  for (int i = 0; i < 100; ++i) {
    const IntervalProblem at_one = gen.next(1.0);
    const IntervalSolution s1 = solve(at_one);
    EXPECT_EQ(s1.form, SolutionForm::Beta1);
    for (double offset : {-1e-7, 1e-7}) {
      IntervalProblem p = at_one;
      p.beta = 1.0 + offset;
      const IntervalSolution s = solve(p);
      EXPECT_NEAR(s.boundary.zmp_start, s1.boundary.zmp_start, 1e-6);
      EXPECT_NEAR(s.boundary.zmp_end, s1.boundary.zmp_end, 1e-6);
      EXPECT_NEAR(s.boundary.com_end, s1.boundary.com_end, 1e-6);
      EXPECT_NEAR(s.boundary.velocity_end, s1.boundary.velocity_end, 1e-6);
    }
  }
}

TEST(BcrSolver, SmallQ1Q2DriveTheZmpEndsToTheirDesiredValues) {
  // Appendix III, eq. (66): q1, q2 -> 0 with q3, q4 fixed gives xZ0 -> dxZ0, xZT -> dxZT, and the
  // goal state becomes the free response (11) to that ZMP.
  IntervalProblem p = test::paper_example();
  double previous_gap = 1.0;
  for (double q : {1e-2, 1e-4, 1e-6, 1e-8, 1e-10, 1e-12}) {
    p.weights = {q, q, 1.0, 20.0};
    const IntervalSolution s = solve(p);
    const double gap = std::max(std::abs(s.boundary.zmp_start - p.desired.zmp_start),
                                std::abs(s.boundary.zmp_end - p.desired.zmp_end));
    EXPECT_LT(gap, previous_gap);
    previous_gap = gap;
  }
  EXPECT_LT(previous_gap, 1e-8);
  // The goal state is the initial-value problem's answer for the desired ZMP ends.
  const IntervalSolution s = solve(p);
  IntervalSolution free_response = s;
  free_response.boundary.zmp_start = p.desired.zmp_start;
  free_response.boundary.zmp_end = p.desired.zmp_end;
  AxisTrajectory shape;
  shape.set_exponential(p, free_response);
  const auto reached = test::integrate_lipm(p.omega, p.T, p.initial.position, p.initial.velocity,
                                            [&](double t) { return shape.zmp(t); });
  EXPECT_NEAR(s.boundary.com_end, reached.position, 1e-8);
  EXPECT_NEAR(s.boundary.velocity_end, reached.velocity, 1e-8);
}

TEST(BcrSolver, SmallQ3Q4DriveTheGoalStateToItsDesiredValue) {
  IntervalProblem p = test::paper_example();
  double previous_gap = 1.0;
  for (double q : {1e-2, 1e-4, 1e-6, 1e-8}) {
    p.weights = {20.0, 0.12, q, q};
    const IntervalSolution s = solve(p);
    const double gap = std::max(std::abs(s.boundary.com_end - p.desired.com_end),
                                std::abs(s.boundary.velocity_end - p.desired.velocity_end) / p.omega);
    EXPECT_LT(gap, previous_gap);
    previous_gap = gap;
  }
  EXPECT_LT(previous_gap, 1e-8);
}

TEST(BcrSolver, LargerWeightLetsThatValueStrayMore) {
  // Q^-1 weighs the cost: raising q3 relaxes the COM goal.
  IntervalProblem p = test::paper_example();
  p.weights = {20.0, 0.12, 0.1, 20.0};
  const double tight = std::abs(solve(p).boundary.com_end - p.desired.com_end);
  p.weights.q3 = 10.0;
  const double loose = std::abs(solve(p).boundary.com_end - p.desired.com_end);
  EXPECT_GT(loose, tight);
}

TEST(BcrSolver, WorkspaceReuseOfTheBoundaryRowsChangesNothing) {
  // The solver keeps the rows of the last (omega, T, beta) in its workspace; answers must be the
  // same bits as a fresh solve, whether the next problem shares them or not.
  test::ProblemGenerator gen(77);
  const BcrSolver solver;
  auto workspace = solver.make_workspace();
  IntervalProblem p = gen.next(0.7);
  for (int i = 0; i < 100; ++i) {
    if (i % 3 == 0) p = gen.next(i % 2 ? 1.0 : gen.uniform(0.3, 2.0));  // new rows
    else p.initial = {gen.uniform(-0.1, 0.1), gen.uniform(-0.5, 0.5)};   // same rows, new axis
    IntervalSolution cached, fresh;
    solver.solve(p, *workspace, cached);
    solve_bcr(p, fresh);
    EXPECT_EQ(cached.boundary.zmp_start, fresh.boundary.zmp_start);
    EXPECT_EQ(cached.boundary.com_end, fresh.boundary.com_end);
    EXPECT_EQ(cached.boundary.velocity_end, fresh.boundary.velocity_end);
    EXPECT_EQ(cached.C1, fresh.C1);
    EXPECT_EQ(cached.C2, fresh.C2);
  }
}

TEST(BcrSolver, PaperExampleGoldenValues) {
  // Golden values of the example interval (the first lateral kick of the forward walk), from the
  // long-double reference; tolerance 1e-12 absolute (all values are below 1).
  const IntervalProblem p = test::paper_example();
  const IntervalSolution s = solve(p);
  const auto r = test::reference_solve(p);
  EXPECT_NEAR(s.boundary.zmp_start, static_cast<double>(r.xZ0), 1e-12);
  EXPECT_NEAR(s.boundary.zmp_end, static_cast<double>(r.xZT), 1e-12);
  EXPECT_NEAR(s.boundary.com_end, static_cast<double>(r.xGT), 1e-12);
  EXPECT_NEAR(s.boundary.velocity_end, static_cast<double>(r.vT), 1e-12);
}

}  // namespace
}  // namespace pedilab

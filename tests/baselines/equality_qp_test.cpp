// The KKT LDLT core of qp-ldlt and qp-box: accurate on the indefinite KKT matrix, inertia checked,
// and qp-ldlt's solve allocation-free.
#include <gtest/gtest.h>

#include <Eigen/Core>

#include "baselines/qp/equality_qp.hpp"
#include "core/lipm/relaxed_problem.hpp"
#include "experiments/registry/default_registries.hpp"
#include "tests/support/random_problems.hpp"
#include "tests/support/reference_relaxed.hpp"

namespace pedilab {
namespace {

TEST(EqualityQp, SolvesTheKktSystemToTheLongDoubleReference) {
  // The range-space order Eigen's pivoting picks stays accurate however unequal the weights.
  test::ProblemGenerator gen(7);
  for (int i = 0; i < 2000; ++i) {
    IntervalProblem p = gen.next(i % 5 == 0 ? 1.0 : gen.uniform(0.2, 3.0));
    if (i % 7 == 0) p.weights = {1e-4, 1e4, 1e-4, 1e4};
    RelaxedProblem r;
    pose_relaxed_problem(p, r);
    Eigen::Vector4d xi;
    Eigen::Vector2d lambda;
    const bool factorised = solve_equality_qp<4, 2>(r.q.cwiseInverse(), r.xi_desired, r.D, r.s, xi, lambda);
    ASSERT_TRUE(factorised);
    const auto ref = test::reference_solve(p);
    const double tolerance = std::abs(p.beta - 1.0) > 1e-3 ? 1e-11 : 1e-6;
    EXPECT_LT(test::relative_error(xi(0), ref.xZ0), tolerance) << i;
    EXPECT_LT(test::relative_error(xi(1), ref.xZT), tolerance) << i;
    EXPECT_LT(test::relative_error(xi(2), ref.xGT), tolerance) << i;
    EXPECT_LT(test::relative_error(xi(3) * p.omega, ref.vT), tolerance) << i;
    // Stationarity with the returned multipliers: Q^-1 (xi - xi_d) = -D^T lambda.
    const Eigen::Vector4d residual = (xi - r.xi_desired).cwiseQuotient(r.q) + r.D.transpose() * lambda;
    EXPECT_LT(residual.cwiseAbs().maxCoeff(), 1e-9 * (1.0 + lambda.cwiseAbs().maxCoeff())) << i;
  }
}

TEST(EqualityQp, RefusesARankDeficientConstraintMatrix) {
  Eigen::Matrix<double, 2, 4> A;
  A << 1.0, 2.0, 0.0, 1.0,
       2.0, 4.0, 0.0, 2.0;  // rank 1: the Schur complement is singular
  Eigen::Vector4d x;
  Eigen::Vector2d lambda;
  const bool factorised = solve_equality_qp<4, 2>(Eigen::Vector4d::Ones(), Eigen::Vector4d::Zero(),
                                                  A, Eigen::Vector2d(1.0, 2.0), x, lambda);
  EXPECT_FALSE(factorised);
}

TEST(EqualityQp, QpLdltSolveAllocatesNothingFromEigen) {
  const auto solver = default_registries().solvers.create("qp-ldlt", SolverSettings{});
  auto workspace = solver->make_workspace();
  test::ProblemGenerator gen(3);
  std::vector<IntervalProblem> problems;
  for (int i = 0; i < 64; ++i) problems.push_back(gen.next());
  IntervalSolution solution;
  Eigen::internal::set_is_malloc_allowed(false);  // any Eigen heap allocation now aborts
  for (const auto& p : problems) solver->solve(p, *workspace, solution);
  Eigen::internal::set_is_malloc_allowed(true);
  EXPECT_EQ(solution.diagnostics.status, SolveStatus::Solved);
}

}  // namespace
}  // namespace pedilab

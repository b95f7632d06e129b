// The dense Goldfarb-Idnani QP solver: the KKT conditions on random feasible instances of several
// sizes (with equalities, redundant equalities, duplicated rows and degenerate vertices), a
// textbook instance, warm starts that change the work but never the optimum, infeasible and
// broken instances reported as such, and no allocation when warm.
#include <gtest/gtest.h>

#include <limits>
#include <ostream>
#include <vector>

#include "baselines/qp/dense_qp.hpp"
#include "tests/mpc/random_qp.hpp"
#include "tests/support/allocation_counter.hpp"

namespace pedilab {
namespace {

using test::Qp;
using test::QpShape;

SolveStatus solve(DenseQpSolver& solver, const Qp& qp, std::span<const int> warm = {}) {
  EXPECT_TRUE(solver.set_hessian(qp.H));
  return solver.solve(qp.g, qp.A_eq, qp.b_eq, qp.A_in, qp.b_in, warm);
}

DenseQpSolver solver_for(const QpShape& s) {
  return DenseQpSolver({s.variables, s.equalities + s.redundant_equalities, s.inequalities + s.duplicated_rows});
}

struct KktCase {
  const char* name;
  QpShape shape;
};

void PrintTo(const KktCase& c, std::ostream* os) { *os << c.name; }

class DenseQpKkt : public ::testing::TestWithParam<KktCase> {};

TEST_P(DenseQpKkt, SolutionsSatisfyTheKktConditions) {
  const QpShape shape = GetParam().shape;
  test::QpGenerator gen(7);
  DenseQpSolver solver = solver_for(shape);
  int active_total = 0;
  for (int trial = 0; trial < 200; ++trial) {
    const Qp qp = gen.next(shape);
    ASSERT_EQ(solve(solver, qp), SolveStatus::Solved) << "trial " << trial;
    const test::KktResiduals r = test::kkt_residuals(qp, solver);
    const double scale = 1.0 + qp.g.cwiseAbs().maxCoeff();
    EXPECT_LT(r.stationarity, 1e-9 * scale) << "trial " << trial;
    EXPECT_LT(r.primal, 1e-9) << "trial " << trial;
    EXPECT_EQ(r.dual, 0.0) << "trial " << trial;
    EXPECT_LT(r.complementarity, 1e-9 * scale) << "trial " << trial;
    EXPECT_LE(solver.violation(), 1e-9);
    if (qp.known_solution.size() > 0) {
      EXPECT_LT((solver.solution() - qp.known_solution).cwiseAbs().maxCoeff(), 1e-8) << "trial " << trial;
    }
    // The reported active set is where the multipliers live.
    for (int i = 0; i < qp.A_in.rows(); ++i) {
      const bool listed = std::find(solver.active_inequalities().begin(), solver.active_inequalities().end(), i) !=
                          solver.active_inequalities().end();
      if (!listed) {
        EXPECT_EQ(solver.inequality_multipliers()(i), 0.0);
      }
    }
    active_total += static_cast<int>(solver.active_inequalities().size());
  }
  if (shape.inequalities > 0) {
    EXPECT_GT(active_total, 0) << "no instance had an active row: the test is vacuous";
  }
}

INSTANTIATE_TEST_SUITE_P(
    Sizes, DenseQpKkt,
    ::testing::Values(KktCase{"unconstrained_6", {6, 0, 0}}, KktCase{"small_3x6", {3, 0, 6}},
                      KktCase{"equalities_only_8x3", {8, 3, 0}}, KktCase{"mixed_10x2x30", {10, 2, 30}},
                      KktCase{"spline_like_18x165", {18, 0, 165}}, KktCase{"mpc_like_32x96", {32, 0, 96}},
                      KktCase{"redundant_rows_12x3x24", {12, 3, 24, 2, 10}},
                      KktCase{"degenerate_vertex_6x20", {6, 0, 20, 0, 4, true}},
                      KktCase{"degenerate_vertex_with_equalities_9x2x30", {9, 2, 30, 1, 6, true}}),
    [](const auto& param_info) { return std::string(param_info.param.name); });

// Nocedal & Wright, Numerical Optimization (2nd ed.), Example 16.4: x* = (1.4, 1.7), one active row.
TEST(DenseQp, SolvesTheTextbookExample) {
  Qp qp;
  qp.H = 2.0 * Eigen::Matrix2d::Identity();
  qp.g = Eigen::Vector2d(-2.0, -5.0);
  qp.A_eq.resize(0, 2);
  qp.b_eq.resize(0);
  qp.A_in.resize(5, 2);
  qp.A_in << -1, 2, 1, 2, 1, -2, -1, 0, 0, -1;  // x1 - 2 x2 + 2 >= 0 ... as rows <=
  qp.b_in.resize(5);
  qp.b_in << 2, 6, 2, 0, 0;
  DenseQpSolver solver({2, 0, 5});
  ASSERT_EQ(solve(solver, qp), SolveStatus::Solved);
  EXPECT_NEAR(solver.solution()(0), 1.4, 1e-14);
  EXPECT_NEAR(solver.solution()(1), 1.7, 1e-14);
  ASSERT_EQ(solver.active_inequalities().size(), 1u);
  EXPECT_EQ(solver.active_inequalities()[0], 0);
  EXPECT_NEAR(solver.inequality_multipliers()(0), 0.8, 1e-14);
  EXPECT_NEAR(solver.objective(), 0.8 - 7.25, 1e-13);  // q(x*) = 0.8 less the dropped constant 7.25
}

TEST(DenseQp, AWarmStartChangesTheWorkNotTheOptimum) {
  const QpShape shape{20, 2, 60};
  test::QpGenerator gen(3);
  DenseQpSolver cold = solver_for(shape), warm = solver_for(shape);
  int cold_iterations = 0, warm_iterations = 0;
  for (int trial = 0; trial < 100; ++trial) {
    const Qp qp = gen.next(shape);
    ASSERT_EQ(solve(cold, qp), SolveStatus::Solved);
    const std::vector<int> active(cold.active_inequalities().begin(), cold.active_inequalities().end());
    // The optimal set: nothing left to do. A wrong guess (every row, then rows in reverse): the
    // same optimum, and the guessed rows with negative multipliers are dropped.
    ASSERT_EQ(solve(warm, qp, active), SolveStatus::Solved);
    EXPECT_EQ(warm.iterations(), 0);
    EXPECT_EQ(warm.warm_start_kept(), static_cast<int>(active.size()));
    EXPECT_LT((warm.solution() - cold.solution()).cwiseAbs().maxCoeff(), 1e-10);
    std::vector<int> everything(static_cast<std::size_t>(qp.A_in.rows()));
    for (std::size_t i = 0; i < everything.size(); ++i) everything[i] = static_cast<int>(everything.size() - 1 - i);
    ASSERT_EQ(solve(warm, qp, everything), SolveStatus::Solved);
    EXPECT_LT((warm.solution() - cold.solution()).cwiseAbs().maxCoeff(), 1e-10);
    EXPECT_LE(warm.warm_start_kept(), shape.variables - shape.equalities);
    // A perturbed problem warm-started from the first one's active set, as the MPC does.
    Qp moved = qp;
    moved.g += 0.05 * qp.g.norm() * Eigen::VectorXd::Ones(shape.variables) / shape.variables;
    ASSERT_EQ(solve(cold, moved), SolveStatus::Solved);
    cold_iterations += cold.iterations();
    ASSERT_EQ(solve(warm, moved, active), SolveStatus::Solved);
    warm_iterations += warm.iterations();
    EXPECT_LT((warm.solution() - cold.solution()).cwiseAbs().maxCoeff(), 1e-9);
    EXPECT_LT(test::kkt_residuals(moved, warm).stationarity, 1e-9 * (1.0 + moved.g.cwiseAbs().maxCoeff()));
  }
  EXPECT_LT(warm_iterations, cold_iterations / 2);
}

TEST(DenseQp, ReportsInfeasibleProblems) {
  DenseQpSolver solver({3, 3, 4});
  Qp qp;
  qp.H = Eigen::Matrix3d::Identity();
  qp.g = Eigen::Vector3d(1.0, -2.0, 0.5);
  // x0 <= 0 and x0 >= 1.
  qp.A_eq.resize(0, 3);
  qp.b_eq.resize(0);
  qp.A_in.setZero(2, 3);
  qp.A_in(0, 0) = 1.0;
  qp.A_in(1, 0) = -1.0;
  qp.b_in = Eigen::Vector2d(0.0, -1.0);
  EXPECT_EQ(solve(solver, qp), SolveStatus::Infeasible);
  // The same with a third row tight at the unconstrained minimum, and from a warm start.
  const std::vector<int> warm{1, 0};
  EXPECT_EQ(solve(solver, qp, warm), SolveStatus::Infeasible);
  // x0 + x1 = 1, x0 + x1 = 2 (dependent and inconsistent equalities).
  qp.A_eq.setZero(2, 3);
  qp.A_eq.row(0) << 1.0, 1.0, 0.0;
  qp.A_eq.row(1) << 2.0, 2.0, 0.0;
  qp.b_eq = Eigen::Vector2d(1.0, 4.0);
  qp.A_in.resize(0, 3);
  qp.b_in.resize(0);
  EXPECT_EQ(solve(solver, qp), SolveStatus::Infeasible);
  // Equalities fixing x = (1, 1, 1) and a row x2 <= 0.
  qp.A_eq = Eigen::Matrix3d::Identity();
  qp.b_eq = Eigen::Vector3d::Ones();
  qp.A_in.setZero(1, 3);
  qp.A_in(0, 2) = 1.0;
  qp.b_in.setZero(1);
  EXPECT_EQ(solve(solver, qp), SolveStatus::Infeasible);
  // Feasible again: the solver is not left in a bad state.
  qp.b_in(0) = 2.0;
  EXPECT_EQ(solve(solver, qp), SolveStatus::Solved);
  EXPECT_LT((solver.solution() - Eigen::Vector3d::Ones()).norm(), 1e-14);
}

TEST(DenseQp, NeverPassesANanOrAnIndefiniteHessian) {
  test::QpGenerator gen(5);
  const QpShape shape{6, 1, 12};
  DenseQpSolver solver = solver_for(shape);
  Qp qp = gen.next(shape);
  Eigen::MatrixXd indefinite = qp.H;
  indefinite(2, 2) = -1.0;
  EXPECT_FALSE(solver.set_hessian(indefinite));
  EXPECT_EQ(solver.solve(qp.g, qp.A_eq, qp.b_eq, qp.A_in, qp.b_in), SolveStatus::NumericalFailure);
  EXPECT_FALSE(solver.set_hessian(Eigen::MatrixXd::Zero(6, 6)));  // semidefinite is not enough
  Eigen::MatrixXd nan_hessian = qp.H;
  nan_hessian(1, 0) = std::numeric_limits<double>::quiet_NaN();
  EXPECT_FALSE(solver.set_hessian(nan_hessian));
  ASSERT_EQ(solve(solver, qp), SolveStatus::Solved);
  for (auto* value : {&qp.g(3), &qp.A_in(4, 1), &qp.b_in(7), &qp.A_eq(0, 5), &qp.b_eq(0)}) {
    const double kept = *value;
    *value = std::numeric_limits<double>::quiet_NaN();
    EXPECT_EQ(solver.solve(qp.g, qp.A_eq, qp.b_eq, qp.A_in, qp.b_in), SolveStatus::NumericalFailure);
    *value = kept;
  }
  EXPECT_EQ(solver.solve(qp.g, qp.A_eq, qp.b_eq, qp.A_in, qp.b_in), SolveStatus::Solved);
}

TEST(DenseQp, StopsAtTheIterationLimit) {
  test::QpGenerator gen(9);
  const QpShape shape{10, 0, 40};
  DenseQpSolver unlimited = solver_for(shape);
  DenseQpSolver limited({10, 0, 40}, {.max_iterations = 1});
  for (int trial = 0; trial < 50; ++trial) {
    const Qp qp = gen.next(shape);
    ASSERT_EQ(solve(unlimited, qp), SolveStatus::Solved);
    const SolveStatus status = solve(limited, qp);
    EXPECT_EQ(status, unlimited.iterations() <= 1 ? SolveStatus::Solved : SolveStatus::IterationLimit);
  }
}

TEST(DenseQp, RefusesSizesBeyondItsCapacity) {
  DenseQpSolver solver({4, 0, 6});
  EXPECT_THROW(solver.set_hessian(Eigen::MatrixXd::Identity(5, 5)), std::invalid_argument);
  EXPECT_THROW(solver.set_hessian(Eigen::MatrixXd::Identity(3, 4)), std::invalid_argument);
  ASSERT_TRUE(solver.set_hessian(Eigen::MatrixXd::Identity(3, 3)));
  EXPECT_THROW(solver.solve(Eigen::VectorXd::Zero(4), Eigen::MatrixXd::Zero(2, 3), Eigen::VectorXd::Zero(2)),
               std::invalid_argument);
  EXPECT_THROW(solver.solve(Eigen::VectorXd::Zero(3), Eigen::MatrixXd::Zero(7, 3), Eigen::VectorXd::Zero(7)),
               std::invalid_argument);
  EXPECT_THROW(solver.solve(Eigen::VectorXd::Zero(3), Eigen::MatrixXd::Zero(1, 3), Eigen::VectorXd::Zero(1),
                            Eigen::MatrixXd::Zero(0, 3), Eigen::VectorXd::Zero(0)),
               std::invalid_argument);  // equalities beyond a capacity of none
}

TEST(DenseQp, AllocatesNothingOnceConstructed) {
  if (!test::allocations_counted()) GTEST_SKIP() << "allocator owned by the sanitizer";
  test::QpGenerator gen(11);
  const QpShape shape{16, 2, 48};
  std::vector<Qp> problems;
  for (int i = 0; i < 20; ++i) problems.push_back(gen.next(shape));
  DenseQpSolver solver({24, 4, 64});  // capacity above the problems' sizes
  std::vector<int> warm;
  warm.reserve(64);
  const long before = test::allocations();
  Eigen::internal::set_is_malloc_allowed(false);  // any Eigen heap allocation now aborts
  for (const Qp& qp : problems) {
    solver.set_hessian(qp.H);
    solver.solve(qp.g, qp.A_eq, qp.b_eq, qp.A_in, qp.b_in, warm);
    warm.assign(solver.active_inequalities().begin(), solver.active_inequalities().end());
    solver.solve(qp.g, qp.A_eq, qp.b_eq, qp.A_in, qp.b_in, warm);
  }
  Eigen::internal::set_is_malloc_allowed(true);
  EXPECT_EQ(test::allocations() - before, 0);
  EXPECT_EQ(solver.status(), SolveStatus::Solved);
}

}  // namespace
}  // namespace pedilab

// The cross-check interval solvers (qp-ldlt, ipopt, nlopt, ceres) against the paper's closed form
// and the long-double reference on random problems, and their status reporting.
#include <gtest/gtest.h>

#include <cmath>
#include <ostream>
#include <string>
#include <thread>
#include <vector>

#include "baselines/common/solve_outcome.hpp"
#include "core/lipm/interval_problem_check.hpp"
#include "experiments/registry/default_registries.hpp"
#include "planners/bcr/bcr_solver.hpp"
#include "tests/support/paper_interval.hpp"
#include "tests/support/random_problems.hpp"
#include "tests/support/reference_relaxed.hpp"
#include "tests/support/registry_cases.hpp"
#include "tests/support/skip_unless_built.hpp"

namespace pedilab {
namespace {

struct CrossCheck {
  std::string solver;
  double tolerance;  // against bcr: the solver's declared PlannerTraits::agreement_with_bcr
};

// Every solver that declares an agreement with bcr, at the tolerance it declares.
std::vector<CrossCheck> cross_checks() {
  std::vector<CrossCheck> out;
  for (const auto& e : default_registries().solvers.entries()) {
    if (e.traits.agreement_with_bcr) out.push_back({e.name, *e.traits.agreement_with_bcr});
  }
  return out;
}

// For the test's name in CTest (without it, gtest prints the struct's bytes).
void PrintTo(const CrossCheck& c, std::ostream* os) { *os << c.solver << " to " << c.tolerance; }

double beta_for_case(int i, test::ProblemGenerator& gen) {
  switch (i % 6) {
    case 0: return 1.0;
    case 1: return gen.uniform(0.2, 0.999);
    case 2: return gen.uniform(1.001, 3.0);
    case 3: return 1.0 + gen.uniform(-1e-3, 1e-3);
    case 4: return 1.0 + gen.uniform(-1e-7, 1e-7);  // across the Beta1 band
    default: return gen.uniform(0.3, 1.5);          // IntervalSolve's benchmark range
  }
}

IntervalSolution solve_with(const IntervalSolver& solver, IntervalSolverWorkspace& ws,
                            const IntervalProblem& p) {
  IntervalSolution s;
  solver.solve(p, ws, s);
  return s;
}

class CrossCheckSolver : public ::testing::TestWithParam<CrossCheck> {};

TEST_P(CrossCheckSolver, AgreesWithBcrAndTheReference) {
  const CrossCheck c = GetParam();
  const auto solver = default_registries().solvers.create(c.solver, SolverSettings{});
  auto workspace = solver->make_workspace();  // one workspace reused over every problem
  test::ProblemGenerator gen(4242);
  double worst_bcr = 0.0;
  for (int i = 0; i < 300; ++i) {
    const IntervalProblem p = gen.next(beta_for_case(i, gen));
    ASSERT_FALSE(check_interval_problem(p));
    const IntervalSolution s = solve_with(*solver, *workspace, p);
    ASSERT_EQ(s.diagnostics.status, SolveStatus::Solved)
        << c.solver << " case " << i << ": " << s.diagnostics.detail;
    EXPECT_LE(s.diagnostics.constraint_violation, 1e-9) << i;
    IntervalSolution b;
    solve_bcr(p, b);
    EXPECT_EQ(s.form, b.form) << i;
    const std::pair<double, double> pairs[] = {
        {s.boundary.zmp_start, b.boundary.zmp_start}, {s.boundary.zmp_end, b.boundary.zmp_end},
        {s.boundary.com_end, b.boundary.com_end}, {s.boundary.velocity_end, b.boundary.velocity_end},
        {s.C1, b.C1}, {s.C2, b.C2}};
    for (const auto& [got, want] : pairs) {
      const double e = test::relative_error(got, want);
      worst_bcr = std::max(worst_bcr, e);
      EXPECT_LT(e, c.tolerance) << c.solver << " case " << i << " beta " << p.beta;
    }
    // The reference is long double, but its General-form C loses precision near beta = 1.
    const double reference_tolerance = std::abs(p.beta - 1.0) > 1e-3 ? c.tolerance : 1e-6;
    const auto r = test::reference_solve(p);
    EXPECT_LT(test::relative_error(s.boundary.zmp_start, r.xZ0), reference_tolerance) << i;
    EXPECT_LT(test::relative_error(s.boundary.zmp_end, r.xZT), reference_tolerance) << i;
    EXPECT_LT(test::relative_error(s.boundary.com_end, r.xGT), reference_tolerance) << i;
    EXPECT_LT(test::relative_error(s.boundary.velocity_end, r.vT), reference_tolerance) << i;
  }
  RecordProperty("worst_relative_error_vs_bcr", std::to_string(worst_bcr));
}

TEST_P(CrossCheckSolver, HoldsUpWithExtremeWeightRatios) {
  // q spanning 1e-4 .. 1e4: D Q D^T and the KKT matrix are as ill-conditioned as weights make them.
  const CrossCheck c = GetParam();
  const auto solver = default_registries().solvers.create(c.solver, SolverSettings{});
  auto workspace = solver->make_workspace();
  test::ProblemGenerator gen(77);
  for (int i = 0; i < 40; ++i) {
    IntervalProblem p = gen.next(beta_for_case(i, gen));
    p.weights = i % 2 ? RelaxationWeights{1e-4, 1e4, 1e-4, 1e4} : RelaxationWeights{1e4, 1e-4, 1e4, 1e-4};
    const IntervalSolution s = solve_with(*solver, *workspace, p);
    ASSERT_EQ(s.diagnostics.status, SolveStatus::Solved) << c.solver << " case " << i;
    IntervalSolution b;
    solve_bcr(p, b);
    EXPECT_LT(test::relative_error(s.boundary.zmp_start, b.boundary.zmp_start), c.tolerance) << i;
    EXPECT_LT(test::relative_error(s.boundary.zmp_end, b.boundary.zmp_end), c.tolerance) << i;
    EXPECT_LT(test::relative_error(s.boundary.com_end, b.boundary.com_end), c.tolerance) << i;
    EXPECT_LT(test::relative_error(s.boundary.velocity_end, b.boundary.velocity_end), c.tolerance) << i;
  }
}

INSTANTIATE_TEST_SUITE_P(Baselines, CrossCheckSolver, ::testing::ValuesIn(cross_checks()),
                         [](const auto& param_info) { return test::test_name(param_info.param.solver); });

IntervalSolution solve_once(const char* name, const SolverSettings& settings, const IntervalProblem& p) {
  const auto solver = default_registries().solvers.create(name, settings);
  auto ws = solver->make_workspace();
  return solve_with(*solver, *ws, p);
}

TEST(CrossCheckStatus, NloptIterationLimitIsReportedNotPassedAsSolved) {
  PEDILAB_SKIP_UNLESS_SOLVER_BUILT("nlopt");
  SolverSettings one;
  one.max_iterations = 1;
  const IntervalSolution nlopt = solve_once("nlopt", one, test::paper_example());
  EXPECT_EQ(nlopt.diagnostics.status, SolveStatus::IterationLimit) << nlopt.diagnostics.detail;
  EXPECT_STREQ(nlopt.diagnostics.detail, "MAXEVAL_REACHED");
}

TEST(CrossCheckStatus, IpoptIterationLimitIsReportedNotPassedAsSolved) {
  PEDILAB_SKIP_UNLESS_SOLVER_BUILT("ipopt");
  SolverSettings none;
  none.max_iterations = 0;
  const IntervalSolution ipopt = solve_once("ipopt", none, test::paper_example());
  EXPECT_EQ(ipopt.diagnostics.status, SolveStatus::IterationLimit) << ipopt.diagnostics.detail;
  EXPECT_STREQ(ipopt.diagnostics.detail, "Maximum_Iterations_Exceeded");
}

TEST(CrossCheckStatus, CeresIterationLimitIsReportedNotPassedAsSolved) {
  PEDILAB_SKIP_UNLESS_SOLVER_BUILT("ceres");
  SolverSettings none;
  none.max_iterations = 0;
  const IntervalSolution ceres = solve_once("ceres", none, test::paper_example());
  EXPECT_EQ(ceres.diagnostics.status, SolveStatus::IterationLimit) << ceres.diagnostics.detail;
  EXPECT_STREQ(ceres.diagnostics.detail, "NO_CONVERGENCE");
}

TEST(CrossCheckStatus, ALibrarySuccessAtAnInfeasiblePointIsInfeasible) {
  // The rule every baseline applies to what its library reports (NLopt's SLSQP once reported
  // XTOL_REACHED at an infeasible point; on these linear constraints it did not reproduce, so the
  // rule is checked here directly).
  EXPECT_EQ(classify_outcome(SolveStatus::Solved, true, 1e-6, 1e-9), SolveStatus::Infeasible);
  EXPECT_EQ(classify_outcome(SolveStatus::Solved, true, 1e-10, 1e-9), SolveStatus::Solved);
  EXPECT_EQ(classify_outcome(SolveStatus::IterationLimit, true, 1e-6, 1e-9), SolveStatus::IterationLimit);
  EXPECT_EQ(classify_outcome(SolveStatus::Solved, false, 0.0, 1e-9), SolveStatus::NumericalFailure);
  EXPECT_EQ(classify_outcome(SolveStatus::Solved, true, std::nan(""), 1e-9), SolveStatus::NumericalFailure);
}

TEST(CrossCheckStatus, IpoptSolvesFromSeveralThreadsAtOnce) {
  // MUMPS is not thread-safe: the Ipopt lock must make concurrent workspaces safe and exact.
  PEDILAB_SKIP_UNLESS_SOLVER_BUILT("ipopt");
  const auto solver = default_registries().solvers.create("ipopt", SolverSettings{});
  test::ProblemGenerator gen(31);
  std::vector<IntervalProblem> problems;
  for (int i = 0; i < 40; ++i) problems.push_back(gen.next());
  std::vector<IntervalSolution> sequential(problems.size());
  {
    auto ws = solver->make_workspace();
    for (std::size_t i = 0; i < problems.size(); ++i) solver->solve(problems[i], *ws, sequential[i]);
  }
  std::vector<IntervalSolution> parallel(problems.size());
  auto run = [&](std::size_t first) {
    auto ws = solver->make_workspace();
    for (std::size_t i = first; i < problems.size(); i += 2) solver->solve(problems[i], *ws, parallel[i]);
  };
  std::thread a(run, 0), b(run, 1);
  a.join();
  b.join();
  for (std::size_t i = 0; i < problems.size(); ++i) {
    EXPECT_EQ(parallel[i].diagnostics.status, SolveStatus::Solved);
    EXPECT_EQ(parallel[i].boundary.com_end, sequential[i].boundary.com_end) << i;  // deterministic
  }
}

}  // namespace
}  // namespace pedilab

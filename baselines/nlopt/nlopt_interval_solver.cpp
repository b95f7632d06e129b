// nlopt: the relaxed problem of core/lipm/relaxed_problem.hpp with SLSQP.
// What NLopt allocates: the optimizer object and its callback records once per workspace;
// SLSQP's work arrays on every optimize() call (inside NLopt, not avoidable through its API).
#include "baselines/nlopt/nlopt_interval_solver.hpp"

#include <cmath>
#include <vector>

#include "baselines/common/solve_outcome.hpp"
#include "baselines/nlopt/nlopt_status.hpp"
#include "core/lipm/relaxed_problem.hpp"

namespace pedilab {

namespace {

double objective(unsigned, const double* x, double* gradient, void* data) {
  const auto& problem = *static_cast<const RelaxedProblem*>(data);
  const Eigen::Map<const Eigen::Vector4d> xi(x);
  if (gradient != nullptr) {
    Eigen::Vector4d::Map(gradient) = (xi - problem.xi_desired).cwiseQuotient(problem.q);
  }
  return relaxed_cost(problem, xi);
}

// result = D xi - s; gradient is the 2x4 Jacobian in row-major order, i.e. D.
void equality(unsigned, double* result, unsigned, const double* x, double* gradient, void* data) {
  const auto& problem = *static_cast<const RelaxedProblem*>(data);
  Eigen::Vector2d::Map(result) = constraint_residual(problem, Eigen::Map<const Eigen::Vector4d>(x));
  if (gradient != nullptr) Eigen::Matrix<double, 2, 4, Eigen::RowMajor>::Map(gradient) = problem.D;
}

struct NloptIntervalWorkspace final : IntervalSolverWorkspace {
  explicit NloptIntervalWorkspace(const SolverSettings& settings) : optimizer(nlopt::LD_SLSQP, 4) {
    optimizer.set_min_objective(objective, &problem);
    optimizer.add_equality_mconstraint(
        equality, &problem, std::vector<double>(2, kRelaxedConstraintTolerance));
    optimizer.set_xtol_rel(settings.tolerance);
    optimizer.set_ftol_rel(settings.tolerance);
    optimizer.set_maxeval(settings.max_iterations);
  }
  NloptIntervalWorkspace(const NloptIntervalWorkspace&) = delete;  // callbacks point into it
  NloptIntervalWorkspace& operator=(const NloptIntervalWorkspace&) = delete;

  RelaxedProblem problem;
  nlopt::opt optimizer;
  std::vector<double> x = std::vector<double>(4);
};

}  // namespace

std::unique_ptr<IntervalSolverWorkspace> NloptIntervalSolver::make_workspace() const {
  return std::make_unique<NloptIntervalWorkspace>(settings_);
}

void NloptIntervalSolver::solve(const IntervalProblem& problem, IntervalSolverWorkspace& workspace,
                                IntervalSolution& out) const {
  auto& ws = static_cast<NloptIntervalWorkspace&>(workspace);
  pose_relaxed_problem(problem, ws.problem);
  Eigen::Map<Eigen::Vector4d> xi(ws.x.data());
  xi = ws.problem.xi_desired;
  const NloptOutcome outcome = run_nlopt(ws.optimizer, ws.x);
  solution_from_xi(ws.problem, xi, out);
  const bool finite = xi.allFinite() && std::isfinite(out.C1) && std::isfinite(out.C2);
  out.diagnostics.status = classify_outcome(outcome.status, finite,
                                            out.diagnostics.constraint_violation,
                                            kRelaxedConstraintTolerance);
  out.diagnostics.iterations = outcome.evaluations;
  out.diagnostics.detail = outcome.name;
}

}  // namespace pedilab

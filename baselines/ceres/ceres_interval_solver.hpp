#pragma once
// ceres: the relaxed QP (16)-(20) as a least-squares problem for Ceres. The constraint D xi = s is
// eliminated exactly: D = [I, N] as posed, so xi = xi_p + Z z with xi_p = [s; 0], Z = [-N; I]
// (D Z = 0) and z = [xGT, vT/w] free. Four residuals (xi_i(z) - xi_d,i) / sqrt(q_i) with their
// analytic Jacobian, Levenberg-Marquardt from z = [dxGT, dvT/w]. A cross-check of bcr to 1e-6.

#include "core/planning/interval_solver.hpp"

namespace pedilab {

class CeresIntervalSolver final : public IntervalSolver {
 public:
  explicit CeresIntervalSolver(const SolverSettings& settings) : settings_(settings) {}
  std::unique_ptr<IntervalSolverWorkspace> make_workspace() const override;
  void solve(const IntervalProblem& problem, IntervalSolverWorkspace& workspace,
             IntervalSolution& out) const override;

 private:
  SolverSettings settings_;
};

}  // namespace pedilab

#pragma once
// ipopt: the relaxed QP (16)-(20) posed to Ipopt as a general NLP (TNLP): 4 variables xi, the two
// equality constraints D xi = s, objective 1/2 (xi - xi_d)^T Q^-1 (xi - xi_d), exact gradient,
// Jacobian and (constant, diagonal) Hessian, started from xi_d. A cross-check of bcr to 1e-6;
// Ipopt's status is reported, and a point violating D xi = s is a failure whatever Ipopt says.

#include "core/planning/interval_solver.hpp"

namespace pedilab {

class IpoptIntervalSolver final : public IntervalSolver {
 public:
  explicit IpoptIntervalSolver(const SolverSettings& settings) : settings_(settings) {}
  std::unique_ptr<IntervalSolverWorkspace> make_workspace() const override;
  void solve(const IntervalProblem& problem, IntervalSolverWorkspace& workspace,
             IntervalSolution& out) const override;

 private:
  SolverSettings settings_;
};

}  // namespace pedilab

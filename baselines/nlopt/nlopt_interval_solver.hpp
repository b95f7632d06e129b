#pragma once
// nlopt: the relaxed QP (16)-(20) posed to NLopt's SLSQP with analytic gradients: objective
// 1/2 (xi - xi_d)^T Q^-1 (xi - xi_d), the vector equality constraint D xi - s = 0, started from
// xi_d. Stopping on both xtol_rel and ftol_rel (with xtol_rel alone SLSQP stopped at infeasible
// points); whatever NLopt reports, a point with |D xi - s| > 1e-9 m is Infeasible.

#include "core/planning/interval_solver.hpp"

namespace pedilab {

class NloptIntervalSolver final : public IntervalSolver {
 public:
  explicit NloptIntervalSolver(const SolverSettings& settings) : settings_(settings) {}
  std::unique_ptr<IntervalSolverWorkspace> make_workspace() const override;
  void solve(const IntervalProblem& problem, IntervalSolverWorkspace& workspace,
             IntervalSolution& out) const override;

 private:
  SolverSettings settings_;
};

}  // namespace pedilab

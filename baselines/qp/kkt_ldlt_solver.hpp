#pragma once
// qp-ldlt: the relaxed QP (16)-(20) as a generic equality-constrained QP,
//   min 1/2 (xi - xi_d)^T Q^-1 (xi - xi_d)  s.t.  D xi = s,
// its 6x6 KKT system [[Q^-1, D^T], [D, 0]] factorised by Eigen's LDLT (qp/equality_qp.hpp). No
// closed form: a cross-check of planners/bcr to 1e-9. Fixed-size, allocation-free, no iteration.

#include "core/planning/interval_solver.hpp"

namespace pedilab {

class KktLdltSolver final : public StatelessIntervalSolver {
 public:
  void solve(const IntervalProblem& problem, IntervalSolverWorkspace& workspace,
             IntervalSolution& out) const override;
};

}  // namespace pedilab

#pragma once
// The paper's interval solver: the closed-form answer (21) to the relaxed problem (16)-(20) and
// C1, C2 from (22). Allocation-free, fixed-size Eigen, no iteration.

#include "core/planning/interval_solver.hpp"

namespace pedilab {

class BcrSolver final : public StatelessIntervalSolver {
 public:
  void solve(const IntervalProblem& problem, IntervalSolverWorkspace& workspace,
             IntervalSolution& out) const override;
};

// The same computation as a free function (what the solver and the benchmark call).
void solve_bcr(const IntervalProblem& problem, IntervalSolution& out);

}  // namespace pedilab

#pragma once
// The paper's interval solver: the closed-form answer (21) to the relaxed problem (16)-(20) and
// C1, C2 from (22). Allocation-free, fixed-size Eigen, no iteration. Its workspace keeps the
// boundary rows of the last (omega, T, beta): the two axes of an interval share them.

#include "core/lipm/relaxed_problem.hpp"
#include "core/planning/interval_solver.hpp"

namespace pedilab {

struct BcrWorkspace : IntervalSolverWorkspace {
  BoundaryRows rows;
  bool has_rows = false;
};

class BcrSolver final : public IntervalSolverWith<BcrWorkspace> {
 protected:
  void solve_problem(const IntervalProblem& problem, BcrWorkspace& workspace, IntervalSolution& out) const override;
};

// The same computation as free functions (what the solver, the tests and the benchmark call).
void solve_bcr(const IntervalProblem& problem, const BoundaryRows& rows, IntervalSolution& out);
void solve_bcr(const IntervalProblem& problem, IntervalSolution& out);

}  // namespace pedilab

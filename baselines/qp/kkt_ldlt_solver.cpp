// qp-ldlt: the relaxed problem of core/lipm/relaxed_problem.hpp through its KKT system and LDLT.
#include "baselines/qp/kkt_ldlt_solver.hpp"

#include <cmath>
#include <limits>

#include "baselines/common/solve_outcome.hpp"
#include "baselines/qp/equality_qp.hpp"
#include "core/lipm/relaxed_problem.hpp"

namespace pedilab {

void KktLdltSolver::solve(const IntervalProblem& problem, IntervalSolverWorkspace&,
                          IntervalSolution& out) const {
  RelaxedProblem relaxed;
  pose_relaxed_problem(problem, relaxed);
  Eigen::Vector4d xi;
  Eigen::Vector2d multipliers;
  const bool factorised = solve_equality_qp<4, 2>(relaxed.q.cwiseInverse(), relaxed.xi_desired,
                                                  relaxed.D, relaxed.s, xi, multipliers);
  if (!factorised) xi.setConstant(std::numeric_limits<double>::quiet_NaN());
  solution_from_xi(relaxed, xi, out);
  const bool finite = xi.allFinite() && std::isfinite(out.C1) && std::isfinite(out.C2);
  out.diagnostics.status = classify_outcome(SolveStatus::Solved, finite,
                                            out.diagnostics.constraint_violation,
                                            kRelaxedConstraintTolerance);
  out.diagnostics.iterations = 0;
  out.diagnostics.detail = factorised ? "KKT system by Eigen LDLT" : "KKT inertia wrong (rank-deficient D)";
}

}  // namespace pedilab

// Classification of a library's result into SolveStatus (see solve_outcome.hpp).
#include "baselines/common/solve_outcome.hpp"

#include <cmath>

#include "core/lipm/relaxed_problem.hpp"

namespace pedilab {

SolveStatus classify_outcome(SolveStatus reported, bool finite, double violation, double tolerance) {
  if (!finite || !std::isfinite(violation)) return SolveStatus::NumericalFailure;
  if (reported != SolveStatus::Solved) return reported;  // the library already says it failed
  return violation > tolerance ? SolveStatus::Infeasible : SolveStatus::Solved;
}

void finish_relaxed_solve(const RelaxedProblem& problem, const Eigen::Vector4d& xi, const BackendReport& report,
                          IntervalSolution& out) {
  solution_from_xi(problem, xi, out);
  const bool finite = xi.allFinite() && std::isfinite(out.C1) && std::isfinite(out.C2);
  out.diagnostics.status =
      classify_outcome(report.status, finite, out.diagnostics.constraint_violation, kRelaxedConstraintTolerance);
  out.diagnostics.iterations = report.iterations;
  out.diagnostics.detail = report.detail;
}

}  // namespace pedilab

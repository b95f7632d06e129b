#include "planners/bcr/bcr_solver.hpp"

#include <cmath>

#include "core/lipm/relaxed_problem.hpp"

namespace pedilab {

void solve_bcr(const IntervalProblem& problem, const BoundaryRows& rows, IntervalSolution& out) {
  RelaxedProblem relaxed;
  pose_relaxed_problem(problem, rows, relaxed);
  // (21): xi = xi_d - Q D^T (D Q D^T)^-1 (D xi_d - s), written out for D = [I, N]:
  // D Q D^T = diag(q1, q2) + N diag(q3, q4) N^T is 2x2, so one division solves it.
  const Eigen::Vector4d& xd = relaxed.xi_desired;
  const Eigen::Vector4d& q = relaxed.q;
  const double n11 = relaxed.D(0, 2), n12 = relaxed.D(0, 3);
  const double n21 = relaxed.D(1, 2), n22 = relaxed.D(1, 3);
  const double m11 = q(0) + q(2) * n11 * n11 + q(3) * n12 * n12;
  const double m12 = q(2) * n11 * n21 + q(3) * n12 * n22;
  const double m22 = q(1) + q(2) * n21 * n21 + q(3) * n22 * n22;
  const double r1 = xd(0) + n11 * xd(2) + n12 * xd(3) - relaxed.s(0);
  const double r2 = xd(1) + n21 * xd(2) + n22 * xd(3) - relaxed.s(1);
  const double inv_det = 1.0 / (m11 * m22 - m12 * m12);  // > 0: D Q D^T is positive definite
  const double l1 = (m22 * r1 - m12 * r2) * inv_det;
  const double l2 = (m11 * r2 - m12 * r1) * inv_det;
  const Eigen::Vector4d xi(xd(0) - q(0) * l1, xd(1) - q(1) * l2, xd(2) - q(2) * (n11 * l1 + n21 * l2),
                           xd(3) - q(3) * (n12 * l1 + n22 * l2));
  solution_from_xi(relaxed, xi, out);
  const bool finite = std::isfinite(xi.sum() + out.C1 + out.C2);
  out.diagnostics.status = finite ? SolveStatus::Solved : SolveStatus::NumericalFailure;
  out.diagnostics.iterations = 0;
  out.diagnostics.detail = "closed form (21)";
}

void solve_bcr(const IntervalProblem& problem, IntervalSolution& out) {
  BoundaryRows rows;
  compute_boundary_rows(problem.omega, problem.T, problem.beta, rows);
  solve_bcr(problem, rows, out);
}

void BcrSolver::solve_problem(const IntervalProblem& problem, BcrWorkspace& ws, IntervalSolution& out) const {
  if (!ws.has_rows || !ws.rows.same_interval(problem.omega, problem.T, problem.beta)) {
    compute_boundary_rows(problem.omega, problem.T, problem.beta, ws.rows);
    ws.has_rows = true;
  }
  solve_bcr(problem, ws.rows, out);
}

}  // namespace pedilab

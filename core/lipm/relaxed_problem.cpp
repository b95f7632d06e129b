#include "core/lipm/relaxed_problem.hpp"

#include <cmath>

namespace pedilab {

const char* to_string(SolveStatus status) {
  switch (status) {
    case SolveStatus::Solved: return "solved";
    case SolveStatus::IterationLimit: return "iteration_limit";
    case SolveStatus::Infeasible: return "infeasible";
    case SolveStatus::NumericalFailure: return "numerical_failure";
    case SolveStatus::Diverged: return "diverged";
  }
  return "unknown";
}

// Rows 3-4 of C^-1 do not depend on how C1, C2 are parameterised, so they are derived in the
// well-conditioned Beta1 basis of boundary_map.hpp. Writing C = [[A, B], [P, R]] in 2x2 blocks,
// rows 3-4 of C^-1 are [-S^-1 P A^-1, S^-1] with S = R - P A^-1 B, P A^-1 = [[c, sh], [sh, c]]
// (c = cosh wT, sh = sinh wT) and, with r = 1/(beta+1), e = e^{-wT}, h = relative_decay(beta, wT),
// u = e h - sh, v = e (1 - beta h) - c:
//   S = [[r u, 1 - c - r u], [r v, -sh - r v]],  det S = r ((c - 1)(1 + e (1 - beta h)) - e h sh),
//   -S^-1 P A^-1 = -1/det [[r m1 - sh, 1 - c + r m2], [r m1, r m2]],
//   m1 = 1 + h e sh - (1 - beta h) e c,  m2 = h e c - (1 - beta h) e sh.
// Every O(e^{2wT}) term is cancelled analytically (c^2 - sh^2 = 1), which numeric products of S^-1
// and P A^-1 would lose (~e^{wT} eps). Checked in tests/lipm/relaxed_problem_test.cpp.
void compute_boundary_rows(double omega, double T, double beta, BoundaryRows& out) {
  out.omega = omega;
  out.T = T;
  out.beta = beta;
  out.form = solution_form_for(beta);
  // The transcendental calls and most divisions are independent of each other, so they overlap.
  const double s = omega * T;
  const double L = std::exp(s);
  const double e = 1.0 / L;
  const double h = relative_decay(beta, s);
  const double r = 1.0 / (beta + 1.0);
  const double c = 0.5 * (L + e);
  const double sh = 0.5 * (L - e);
  // cosh s - 1 = (L - 1)(1 - e) / 2: each factor loses ~eps/s to cancellation, negligible for
  // intervals with w T > 1e-3.
  const double c_minus_1 = 0.5 * (L - 1.0) * (1.0 - e);
  const double e_c = 0.5 * (1.0 + e * e);   // e cosh s
  const double e_sh = 0.5 * (1.0 - e * e);  // e sinh s
  const double k = 1.0 - beta * h;
  const double u = e * h - sh;
  const double v = e * k - c;
  const double inv_det = 1.0 / (r * (c_minus_1 * (1.0 + e * k) - h * e_sh));
  const double m1 = 1.0 + h * e_sh - k * e_c;
  const double m2 = h * e_c - k * e_sh;
  // d33 d34 / d43 d44 = S^-1 and d31 d32 / d41 d42 = -S^-1 P A^-1.
  out.d33 = (-sh - r * v) * inv_det;
  out.d34 = (c - 1.0 + r * u) * inv_det;
  out.d43 = -(r * v) * inv_det;
  out.d44 = (r * u) * inv_det;
  out.d31 = (sh - r * m1) * inv_det;
  out.d32 = (c_minus_1 - r * m2) * inv_det;
  out.d41 = -(r * m1) * inv_det;
  out.d42 = -(r * m2) * inv_det;
  out.inv_beta_plus_1 = r;
  out.inv_beta_squared_minus_1 =
      out.form == SolutionForm::General ? inverse_beta_squared_minus_1(beta) : 0.0;
}

void pose_relaxed_problem(const IntervalProblem& problem, const BoundaryRows& rows, RelaxedProblem& out) {
  const double w = problem.omega;
  const double inv_w = 1.0 / w;
  out.omega = w;
  out.beta = problem.beta;
  out.form = rows.form;
  out.D << 1.0, 0.0, -rows.d33, -rows.d34,
           0.0, 1.0, -rows.d43, -rows.d44;
  out.initial_scaled << problem.initial.position, problem.initial.velocity * inv_w;
  out.s << rows.d31 * out.initial_scaled(0) + rows.d32 * out.initial_scaled(1),
           rows.d41 * out.initial_scaled(0) + rows.d42 * out.initial_scaled(1);
  const auto& d = problem.desired;
  out.xi_desired << d.zmp_start, d.zmp_end, d.com_end, d.velocity_end * inv_w;
  const auto& q = problem.weights;
  out.q << q.q1, q.q2, q.q3, q.q4;
  out.inv_beta_plus_1 = rows.inv_beta_plus_1;
  out.inv_beta_squared_minus_1 = rows.inv_beta_squared_minus_1;
}

void pose_relaxed_problem(const IntervalProblem& problem, RelaxedProblem& out) {
  BoundaryRows rows;
  compute_boundary_rows(problem.omega, problem.T, problem.beta, rows);
  pose_relaxed_problem(problem, rows, out);
}

double relaxed_cost(const RelaxedProblem& problem, const Eigen::Vector4d& xi) {
  const Eigen::Vector4d e = xi - problem.xi_desired;
  return 0.5 * (e.array().square() / problem.q.array()).sum();
}

Eigen::Vector2d constraint_residual(const RelaxedProblem& problem, const Eigen::Vector4d& xi) {
  return problem.D * xi - problem.s;
}

void solution_from_xi(const RelaxedProblem& problem, const Eigen::Vector4d& xi,
                      IntervalSolution& out) {
  out.boundary.zmp_start = xi(0);
  out.boundary.zmp_end = xi(1);
  out.boundary.com_end = xi(2);
  out.boundary.velocity_end = xi(3) * problem.omega;
  // Rows 1-2 of (13) in the Beta1 basis: x0 = C1 + C2 + xZT, v0/w = C1 - C2 + (xZ0 - xZT)/(beta+1).
  const double d = xi(0) - xi(1);
  const double sum = problem.initial_scaled(0) - xi(1);
  const double difference = problem.initial_scaled(1) - d * problem.inv_beta_plus_1;
  out.C1 = 0.5 * (sum + difference);
  // C2_general = C2_beta1 + (xZ0 - xZT)/(beta^2 - 1); the Beta1 form has no such term.
  out.C2 = 0.5 * (sum - difference) + d * problem.inv_beta_squared_minus_1;
  out.form = problem.form;
  out.diagnostics.constraint_violation = constraint_residual(problem, xi).cwiseAbs().maxCoeff();
}

}  // namespace pedilab

#pragma once
// The relaxed problem of eq. (16)-(20), posed once here for every interval solver (the closed form
// of planners/bcr and the generic cross-check solvers of baselines/ alike):
//   minimise 1/2 (xi - xi_d)^T Q^-1 (xi - xi_d)   subject to  D xi = s,
//   xi = [xZ0, xZT, xGT, vT/w]^T.
// Velocities inside xi are scaled by 1/omega as in the paper; the public types carry m/s.

#include <Eigen/Core>

#include "core/lipm/axis_types.hpp"
#include "core/lipm/boundary_map.hpp"
#include "core/lipm/interval_solution.hpp"

namespace pedilab {

// Rows 3-4 of C^-1 (the d_ij of eq. (15) that D and s need) and the form: they depend on omega, T
// and beta only, so the two axes of an interval share them.
struct BoundaryRows {
  double omega = 0.0;
  double T = 0.0;
  double beta = 0.0;
  SolutionForm form = SolutionForm::General;
  double d31 = 0.0, d32 = 0.0, d33 = 0.0, d34 = 0.0;
  double d41 = 0.0, d42 = 0.0, d43 = 0.0, d44 = 0.0;
  double inv_beta_plus_1 = 0.0;           // 1 / (beta + 1)
  double inv_beta_squared_minus_1 = 0.0;  // 1 / (beta^2 - 1) in the General form, 0 in Beta1

  bool same_interval(double w, double t, double b) const { return w == omega && t == T && b == beta; }
};

// Two transcendental calls, no 4x4 inverse (see relaxed_problem.cpp).
void compute_boundary_rows(double omega, double T, double beta, BoundaryRows& out);

struct RelaxedProblem {
  double omega = 0.0;
  double beta = 0.0;
  SolutionForm form = SolutionForm::General;
  Eigen::Vector4d xi_desired;      // [dxZ0, dxZT, dxGT, dvT/w]
  Eigen::Vector4d q;               // diagonal of Q
  Eigen::Matrix<double, 2, 4> D;   // [[1, 0, -d33, -d34], [0, 1, -d43, -d44]]
  Eigen::Vector2d s;               // [d31 xG0 + d32 v0/w, d41 xG0 + d42 v0/w]
  Eigen::Vector2d initial_scaled;  // [xG0, v0/w]
  double inv_beta_plus_1 = 0.0;           // 1 / (beta + 1)
  double inv_beta_squared_minus_1 = 0.0;  // 1 / (beta^2 - 1) in the General form, 0 in Beta1
};

// Poses the problem; the caller has validated it (check_interval_problem). D and s are rows 3-4
// of C^-1 in closed form. The second form reuses rows already computed for the same omega, T, beta.
void pose_relaxed_problem(const IntervalProblem& problem, RelaxedProblem& out);
void pose_relaxed_problem(const IntervalProblem& problem, const BoundaryRows& rows, RelaxedProblem& out);

// Cost and constraint residual of a candidate xi, for solvers and checks.
double relaxed_cost(const RelaxedProblem& problem, const Eigen::Vector4d& xi);
Eigen::Vector2d constraint_residual(const RelaxedProblem& problem, const Eigen::Vector4d& xi);

// Turns a solved xi into boundary values (vT back in m/s) and C1, C2 of the problem's form. C1, C2
// come from the first two rows of (13): on the constraint D xi = s that is eq. (22) exactly, and
// it meets the initial state to rounding however large C^-1 grows.
void solution_from_xi(const RelaxedProblem& problem, const Eigen::Vector4d& xi,
                      IntervalSolution& out);

}  // namespace pedilab

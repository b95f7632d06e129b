#pragma once
// The equality-constrained QP   min 1/2 (x - x_d)^T H (x - x_d)   s.t.   A x = b,
// H diagonal positive definite, A of full row rank, solved through its KKT system
//   [[H, A^T], [A, 0]] [x; lambda] = [H x_d; b]     (so H (x - x_d) = -A^T lambda)
// factorised by Eigen's LDLT. Shared by qp-ldlt (A = D) and qp-box (A = D plus active bounds).
//
// Why LDLT is valid on this indefinite matrix: Eigen documents LDLT for semidefinite matrices, but
// its pivoting (Eigen 3.4, LDLT.h) picks the largest ORIGINAL diagonal entry of the trailing block,
// so every positive H entry is eliminated before any zero of the lower block. The factorisation is
// therefore exactly range-space elimination: H first (diagonal), then the Schur complement
// -A H^-1 A^T, which is negative definite and which 1x1 pivots factorise stably. The inertia
// (N positive, M negative pivots) is checked, so a rank-deficient A is reported, never used; one
// step of iterative refinement restores the accuracy the squared conditioning costs.
// Measured against the long-double reference: 1.2e-12 worst over 20000 problems with weight
// ratios up to 1e8 (tests/baselines/kkt_ldlt_solver_test.cpp keeps the check).
// Fixed sizes: no heap allocation.

#include <Eigen/Cholesky>
#include <Eigen/Core>

namespace pedilab {

template <int N, int M>
bool solve_equality_qp(const Eigen::Matrix<double, N, 1>& hessian_diagonal,
                       const Eigen::Matrix<double, N, 1>& target,
                       const Eigen::Matrix<double, M, N>& A, const Eigen::Matrix<double, M, 1>& b,
                       Eigen::Matrix<double, N, 1>& x, Eigen::Matrix<double, M, 1>& multipliers) {
  constexpr int K = N + M;
  Eigen::Matrix<double, K, K> kkt;
  kkt.template topLeftCorner<N, N>() = hessian_diagonal.asDiagonal();
  kkt.template topRightCorner<N, M>() = A.transpose();
  kkt.template bottomLeftCorner<M, N>() = A;
  kkt.template bottomRightCorner<M, M>().setZero();
  Eigen::Matrix<double, K, 1> rhs;
  rhs << hessian_diagonal.cwiseProduct(target), b;
  const Eigen::LDLT<Eigen::Matrix<double, K, K>> ldlt(kkt);
  const auto pivots = ldlt.vectorD().array();
  if (ldlt.info() != Eigen::Success || (pivots > 0.0).count() != N || (pivots < 0.0).count() != M) {
    return false;
  }
  Eigen::Matrix<double, K, 1> solution = ldlt.solve(rhs);
  // One step of iterative refinement: the range-space order squares the conditioning of A (with
  // both ZMP ends fixed, A is square and its goal-state block can be ill-conditioned), and the
  // residual of the unrefined solve grew to 1e-9 m there; refined, it is at rounding again.
  solution += ldlt.solve(rhs - kkt * solution);
  x = solution.template head<N>();
  multipliers = solution.template tail<M>();
  return true;
}

}  // namespace pedilab

// DARE by structured doubling and the preview gains (see preview_gains.hpp).
#include "baselines/preview/preview_gains.hpp"

#include <cmath>
#include <stdexcept>

#include <Eigen/LU>

namespace pedilab {

void cart_table_step(double dt, Eigen::Matrix3d& A, Eigen::Vector3d& B) {
  A << 1.0, dt, 0.5 * dt * dt,
       0.0, 1.0, dt,
       0.0, 0.0, 1.0;
  B << dt * dt * dt / 6.0, 0.5 * dt * dt, dt;
}

namespace {

using Matrix4 = Eigen::Matrix4d;
using Vector4 = Eigen::Vector4d;

// X = A^T X (I + G X)^-1 A + H0 with G = B R^-1 B^T: Chu, Fan & Lin (2005), "A structure-preserving
// doubling algorithm for discrete-time algebraic Riccati equations".
Matrix4 solve_dare_by_doubling(const Matrix4& A0, const Vector4& B0, const Matrix4& Q, double R,
                               int& steps) {
  Matrix4 A = A0;
  Matrix4 G = B0 * B0.transpose() / R;
  Matrix4 H = Q;
  for (steps = 1; steps <= 64; ++steps) {
    const Eigen::PartialPivLU<Matrix4> W(Matrix4::Identity() + G * H);
    const Matrix4 W_inv_A = W.solve(A);
    const Matrix4 W_inv_G = W.solve(G);
    const Matrix4 next_H = H + A.transpose() * H * W_inv_A;
    G = G + A * W_inv_G * A.transpose();
    G = 0.5 * (G + G.transpose());
    A = A * W_inv_A;
    const double change = (next_H - H).cwiseAbs().maxCoeff();
    H = 0.5 * (next_H + next_H.transpose());
    if (change <= 1e-14 * H.cwiseAbs().maxCoeff()) return H;
  }
  throw std::runtime_error("preview control: the Riccati doubling did not converge");
}

}  // namespace

PreviewGains compute_preview_gains(double dt, double height, double gravity, double preview_time,
                                   const PreviewControlWeights& weights) {
  PreviewGains g;
  g.dt = dt;
  g.height = height;
  cart_table_step(dt, g.A, g.B);
  g.C << 1.0, 0.0, -height / gravity;
  // Augmented incremental system: state [zmp_k, dX_k], input du_k.
  Matrix4 A = Matrix4::Zero();
  A(0, 0) = 1.0;
  A.block<1, 3>(0, 1) = g.C * g.A;
  A.block<3, 3>(1, 1) = g.A;
  Vector4 B;
  B << g.C.dot(g.B), g.B;
  Matrix4 Q = Matrix4::Zero();
  Q(0, 0) = weights.error;
  const double R = weights.input;
  g.P = solve_dare_by_doubling(A, B, Q, R, g.doubling_steps);

  const double S = R + B.dot(g.P * B);
  const Eigen::RowVector4d K = B.transpose() * g.P * A / S;
  const Matrix4 residual = Q + A.transpose() * g.P * A - A.transpose() * g.P * B * K - g.P;
  g.dare_relative_residual = residual.cwiseAbs().maxCoeff() / g.P.cwiseAbs().maxCoeff();
  g.Gi = K(0);
  g.Gx = K.tail<3>();
  // Gp(1) = -Gi, Gp(j) = S^-1 B^T X_{j-1}, X_1 = -Ac^T P e1, X_j = Ac^T X_{j-1}, Ac = A - B K.
  const Matrix4 Ac_T = (A - B * K).transpose();
  const int N = static_cast<int>(std::lround(preview_time / dt));
  g.Gp.resize(static_cast<std::size_t>(N));
  Vector4 X = -Ac_T * g.P.col(0);
  g.Gp[0] = -g.Gi;
  for (int j = 1; j < N; ++j) {
    g.Gp[static_cast<std::size_t>(j)] = B.dot(X) / S;
    X = Ac_T * X;
  }
  return g;
}

}  // namespace pedilab

#pragma once
// One horizon QP of the mpc planner (Wieber 2006; Herdt et al. 2010): both axes' jerks over the N
// periods of the horizon, U = (u_x,0 .. u_x,N-1, u_y,0 .. u_y,N-1), from the state X_0 (columns x, y
// of (position, velocity, acceleration)):
//   min 1/2 U^T H U + g^T U   s.t.   n_e . z_k <= offset_e - margin   for every edge e of the
//                                    support polygon of every sample k = 1..N
// with the cost of mpc_options.hpp (MpcWeights) and z_k = (Pzs X_0 + Pzu U)_k per axis
// (cart_table_prediction.hpp). The hull's edges couple x and y, hence one QP over both axes.
// H = diag(Q, Q), Q = jerk I + zmp Pzu^T Pzu + velocity Pvu^T Pvu, depends on the period, omega
// and the weights only: it is factorised once per model (set_model) and kept along a walk.
// Rows are laid out sample by sample, edges in the polygon's order; row_sample / row_edge name them.

#include <span>
#include <vector>

#include <Eigen/Core>

#include "baselines/mpc/cart_table_prediction.hpp"
#include "baselines/mpc/mpc_options.hpp"
#include "baselines/mpc/support_schedule.hpp"
#include "baselines/qp/dense_qp.hpp"

namespace pedilab {

class HorizonQp {
 public:
  // Storage for N = options.horizon_steps, allocated here once.
  explicit HorizonQp(const MpcOptions& options);

  // The prediction and H for (period, omega), factorised; nothing to do if they are the model's
  // already. False if H is not positive definite (then every solve reports NumericalFailure).
  bool set_model(double period, double omega);

  // The QP from state X_0 over `samples` (exactly N of them, the horizon's k = 1..N).
  void pose(const Eigen::Matrix<double, 3, 2>& state, std::span<const SupportSample> samples);
  SolveStatus solve(std::span<const int> warm_rows);

  int steps() const { return steps_; }
  const CartTablePrediction& prediction() const { return prediction_; }
  const DenseQpSolver& solver() const { return solver_; }
  // The problem as posed (for checks: the KKT conditions of dense_qp.hpp hold on these).
  const Eigen::MatrixXd& hessian() const { return hessian_; }
  auto gradient() const { return gradient_.head(2 * steps_); }
  auto rows() const { return rows_.topRows(row_count_); }
  auto bounds() const { return bounds_.head(row_count_); }
  int row_count() const { return row_count_; }
  int row_sample(int row) const { return row_sample_[static_cast<std::size_t>(row)]; }  // k - 1
  int row_edge(int row) const { return row_edge_[static_cast<std::size_t>(row)]; }
  int first_row(int sample) const { return first_row_[static_cast<std::size_t>(sample)]; }

  // The solution's first-period jerk of each axis (x, y).
  Eigen::Vector2d first_jerk() const;
  // The ZMP the solution predicts at sample k (0-based: t = (k + 1) period).
  Eigen::Vector2d predicted_zmp(int sample) const;

 private:
  MpcOptions options_;
  int steps_;
  CartTablePrediction prediction_;
  bool model_ok_ = false;
  Eigen::MatrixXd hessian_;
  Eigen::VectorXd gradient_;
  Eigen::MatrixXd rows_;
  Eigen::VectorXd bounds_;
  int row_count_ = 0;
  std::vector<int> row_sample_, row_edge_, first_row_;
  Eigen::Matrix<double, 3, 2> state_ = Eigen::Matrix<double, 3, 2>::Zero();
  Eigen::VectorXd reference_;  // scratch, N: a reference minus the free response
  DenseQpSolver solver_;
};

}  // namespace pedilab

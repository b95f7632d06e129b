#pragma once
// One horizon QP of the mpc-herdt planner (Herdt et al. 2010): the jerks of both axes over the N
// periods of the horizon and the landings its samples depend on (footstep_schedule.hpp),
//   U = (u_x,0 .. u_x,N-1, F_x,0 .. F_x,m-1, u_y,0 .. u_y,N-1, F_y,0 .. F_y,m-1),
// from the state X_0 (columns x, y of (position, velocity, acceleration)):
//   min  alpha/2 |V - V_ref|^2 + beta/2 |Z - (C + S F)|^2 + gamma/2 |u|^2       per axis
//   s.t. n_e . z_k <= offset_e - margin                 (a fixed region: the request's feet), or
//        n_e . (z_k - c_k) <= offset_e - margin         (the sole around c_k, a landing involved),
//        n_e . (F_l - support_l) <= reach_e             (each landing in its kinematic polygon)
// with Z = Pzs X_0 + Pzu u, V = Pvs X_0 + Pvu u (cart_table_prediction.hpp), c_k = C_k + S_k F the
// sample's combination of the feet (C_k from the feet known now or not decided here, S_k the
// weights of the landings that are variables). H = diag(Hb, Hb), Hb = [Q, -beta Pzu^T S;
// -beta S^T Pzu, beta S^T S], Q = gamma I + alpha Pvu^T Pvu + beta Pzu^T Pzu, changes with the
// footstep pattern in the window: it is factorised for every QP (n <= 2 N + 4 N).
// A landing is a variable if a sample of the window weighs it; any other landing a constraint
// needs (the support of a landing whose own stance no sample sees) stands at its command's target.
// Rows are laid out sample by sample (edges in the polygon's order), then landing by landing.

#include <array>
#include <span>
#include <vector>

#include <Eigen/Core>

#include "baselines/mpc/cart_table_prediction.hpp"
#include "baselines/mpc/footstep_schedule.hpp"
#include "baselines/mpc/herdt_options.hpp"
#include "baselines/qp/dense_qp.hpp"

namespace pedilab {

class HerdtQp {
 public:
  // Storage for N = options.horizon_steps and up to 2 N landings, allocated here once.
  explicit HerdtQp(const HerdtOptions& options);

  // The prediction and Q for (period, omega); nothing to do if they are the model's already.
  void set_model(double period, double omega);

  // The QP from state X_0 over `window` (exactly N samples), its landings from `landings`,
  // `reach[0]` / `reach[1]` the kinematic polygons of a left / right landing relative to the support
  // foot's centre. Factorises H: false if it is not positive definite (the solve then fails).
  bool pose(const Eigen::Matrix<double, 3, 2>& state, std::span<const FootstepSample> window,
            std::span<const Landing> landings, const std::array<HalfPlanes, 2>& reach);
  SolveStatus solve(std::span<const int> warm_rows);

  int steps() const { return steps_; }
  int footsteps() const { return footsteps_; }  // m, the landings that are variables
  int variables() const { return 2 * (steps_ + footsteps_); }
  // The variable index (0 .. m - 1) of a landing, -1 if this QP does not decide it.
  int variable_of(int landing) const;
  int landing_of(int variable) const { return variable_landing_[static_cast<std::size_t>(variable)]; }

  const CartTablePrediction& prediction() const { return prediction_; }
  const DenseQpSolver& solver() const { return solver_; }
  // The problem as posed (for checks: the KKT conditions of dense_qp.hpp hold on these).
  auto hessian() const { return hessian_.topLeftCorner(variables(), variables()); }
  auto gradient() const { return gradient_.head(variables()); }
  auto rows() const { return rows_.topLeftCorner(row_count_, variables()); }
  auto bounds() const { return bounds_.head(row_count_); }
  int row_count() const { return row_count_; }
  // A row's sample (k - 1) and -1 for a landing's row; its landing (a variable) and -1 for a sample's.
  int row_sample(int row) const { return row_sample_[static_cast<std::size_t>(row)]; }
  int row_variable(int row) const { return row_variable_[static_cast<std::size_t>(row)]; }
  int row_edge(int row) const { return row_edge_[static_cast<std::size_t>(row)]; }
  int first_row_of_sample(int sample) const { return first_sample_row_[static_cast<std::size_t>(sample)]; }
  int first_row_of_variable(int variable) const { return first_variable_row_[static_cast<std::size_t>(variable)]; }

  // The solution's first-period jerk of each axis (x, y).
  Eigen::Vector2d first_jerk() const;
  // The solution's position of footstep variable v.
  Eigen::Vector2d footstep(int variable) const;
  // What the solution predicts at sample k (0-based: t = (k + 1) period): the ZMP, and the
  // footsteps' combination it is tied to (the ZMP reference, the centre of a sliding sole).
  Eigen::Vector2d predicted_zmp(int sample) const;
  Eigen::Vector2d feet_centre(int sample) const;

 private:
  int column(int axis, int jerk) const { return axis * (steps_ + footsteps_) + jerk; }
  int footstep_column(int axis, int variable) const { return axis * (steps_ + footsteps_) + steps_ + variable; }
  // A foot's fixed position (0 for a variable), and its variable (-1 if none).
  Eigen::Vector2d position_of(const FootRef& foot, int& variable) const;

  HerdtOptions options_;
  int steps_;
  int max_footsteps_;
  CartTablePrediction prediction_;
  bool model_set_ = false;
  Eigen::MatrixXd jerk_block_;  // Q, N x N
  int footsteps_ = 0;
  std::vector<int> variable_of_;        // per landing
  std::vector<int> variable_landing_;   // per variable
  Eigen::MatrixXd weights_;             // S, N x m
  Eigen::MatrixXd fixed_centre_;        // C, N x 2
  Eigen::MatrixXd hessian_;
  Eigen::VectorXd gradient_;
  Eigen::MatrixXd rows_;
  Eigen::VectorXd bounds_;
  int row_count_ = 0;
  std::vector<int> row_sample_, row_variable_, row_edge_, first_sample_row_, first_variable_row_;
  Eigen::Matrix<double, 3, 2> state_ = Eigen::Matrix<double, 3, 2>::Zero();
  Eigen::VectorXd residual_;  // scratch, N
  DenseQpSolver solver_;
};

}  // namespace pedilab

#pragma once
// The cart-table model of one horizontal axis with a piecewise-constant COM jerk (Kajita et al.
// 2003; Wieber 2006): state X = (x, x', x''), jerk u held over each period Tp,
//   X_{k+1} = A X_k + B u_k,   zmp = x - x''/w^2   (the LIPM ZMP of the state),
// and its predictions over N periods (Wieber 2006, eq. (6)-(7)): at t = k Tp, k = 1..N,
//   Z = Pzs X_0 + Pzu U,   V = Pvs X_0 + Pvu U,   U = (u_0 .. u_{N-1}),
// Pzu and Pvu lower triangular (Toeplitz). Built by iterating A and B (preview's cart_table_step),
// exact for the model.

#include <Eigen/Core>

namespace pedilab {

struct CartTablePrediction {
  double period = 0.0;
  double omega = 0.0;
  int steps = 0;
  Eigen::Matrix3d A = Eigen::Matrix3d::Identity();
  Eigen::Vector3d B = Eigen::Vector3d::Zero();
  Eigen::Matrix<double, Eigen::Dynamic, 3> zmp_state;       // Pzs, N x 3
  Eigen::MatrixXd zmp_jerk;                                 // Pzu, N x N
  Eigen::Matrix<double, Eigen::Dynamic, 3> velocity_state;  // Pvs
  Eigen::MatrixXd velocity_jerk;                            // Pvu

  // Sizes the matrices for `steps` and fills them; allocates only when `steps` changes.
  void compute(double period, double omega, int steps);
};

}  // namespace pedilab

#pragma once
// Gains of Kajita et al.'s ZMP preview control (ICRA 2003) on the cart-table model of one axis:
//   X = [x, x', x''],  X_{k+1} = A X_k + B u_k (u the COM jerk, held over dt),  zmp_k = C X_k,
//   C = [1, 0, -zc/g],
//   u_k = -Gi sum_{i<=k} (zmp_i - r_i) - Gx X_k - sum_{j=1..N} Gp(j) r_{k+j},
// from the discrete Riccati equation (DARE) of the incremental system augmented with the ZMP
// (Katayama et al. 1985), state [zmp_k, X_k - X_{k-1}], cost sum Qe e^2 + R du^2. The DARE is
// solved by the structure-preserving doubling algorithm (quadratic convergence, no inverse of A
// needed) and its residual is checked; the result is computed once per (dt, height) and shared.

#include <vector>

#include <Eigen/Core>

namespace pedilab {

struct PreviewControlWeights {
  double error = 1.0;    // Qe on the ZMP error
  double input = 1e-6;   // R on the jerk increment
};

struct PreviewGains {
  double dt = 0.0;
  double height = 0.0;                  // zc [m]
  Eigen::Matrix3d A;
  Eigen::Vector3d B;
  Eigen::RowVector3d C;
  Eigen::Matrix4d P;                    // DARE solution of the augmented system
  double Gi = 0.0;                      // on the summed ZMP error
  Eigen::RowVector3d Gx;                // on the state
  std::vector<double> Gp;               // Gp[j - 1] on r_{k+j}, j = 1..N
  double dare_relative_residual = 0.0;  // |DARE(P) - P| / |P| (max norm)
  int doubling_steps = 0;
};

// Throws std::runtime_error if the doubling does not converge (it does for dt > 0, zc > 0,
// error > 0, input > 0: the augmented system is stabilisable and detectable).
PreviewGains compute_preview_gains(double dt, double height, double gravity, double preview_time,
                                   const PreviewControlWeights& weights);

// The cart-table matrices of step length dt (exact for a jerk held over the step).
void cart_table_step(double dt, Eigen::Matrix3d& A, Eigen::Vector3d& B);

}  // namespace pedilab

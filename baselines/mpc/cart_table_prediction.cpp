#include "baselines/mpc/cart_table_prediction.hpp"

#include "baselines/preview/preview_gains.hpp"

namespace pedilab {

void CartTablePrediction::compute(double period_, double omega_, int steps_) {
  period = period_;
  omega = omega_;
  steps = steps_;
  cart_table_step(period, A, B);
  zmp_state.resize(steps, 3);
  velocity_state.resize(steps, 3);
  zmp_jerk.setZero(steps, steps);
  velocity_jerk.setZero(steps, steps);
  const Eigen::RowVector3d zmp_of(1.0, 0.0, -1.0 / (omega * omega));
  const Eigen::RowVector3d velocity_of(0.0, 1.0, 0.0);
  Eigen::Matrix3d power = A;  // A^k
  Eigen::Vector3d response = B;  // A^(k-1) B: the effect at t = k Tp of the jerk of the first period
  for (int k = 0; k < steps; ++k) {
    zmp_state.row(k) = zmp_of * power;
    velocity_state.row(k) = velocity_of * power;
    const double zmp_response = zmp_of.dot(response);
    const double velocity_response = velocity_of.dot(response);
    for (int j = 0; j + k < steps; ++j) {  // u_j acts on sample j + k + 1 like u_0 on sample k + 1
      zmp_jerk(j + k, j) = zmp_response;
      velocity_jerk(j + k, j) = velocity_response;
    }
    power = A * power;
    response = A * response;
  }
}

}  // namespace pedilab

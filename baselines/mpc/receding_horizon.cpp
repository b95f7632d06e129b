// The shared steps of the mpc planners' receding-horizon loop (see receding_horizon.hpp).
#include "baselines/mpc/receding_horizon.hpp"

#include <algorithm>
#include <array>
#include <cmath>

namespace pedilab {

Eigen::Matrix<double, 3, 2> initial_cart_table_state(const PlanRequest& request) {
  Eigen::Matrix<double, 3, 2> X;
  X.row(0) = request.state.com.position.head<2>().transpose();
  X.row(1) = request.state.com.velocity.head<2>().transpose();
  X.row(2) = request.state.com_acceleration.value_or(Eigen::Vector2d::Zero()).transpose();
  return X;
}

bool starts_in_support_sole(const IntervalPlan& plan, const Eigen::Vector2d& zmp, const SoleGeometry& sole) {
  if (plan.command.foot == StepFoot::Stay) return false;
  return sole_region(plan.start.feet, other_foot(plan.command.foot), sole).contains(zmp);
}

Eigen::Matrix<double, 3, 2> apply_period_jerk(const CartTablePrediction& prediction, double w, int j, double period,
                                              const Eigen::Matrix<double, 3, 2>& X, const Eigen::Vector2d& jerk,
                                              IntervalPlan& out, double& mismatch) {
  const double w2 = w * w;
  const Eigen::Matrix<double, 3, 2> next = prediction.A * X + prediction.B * jerk.transpose();
  for (int a = 0; a < 2; ++a) {
    // Cart-table COM within the period: x + v tau + a tau^2/2 + u tau^3/6; its ZMP x - x''/w^2.
    const double x = X(0, a), v = X(1, a), acc = X(2, a), u = jerk(a);
    const std::array<double, 4> zmp{x - acc / w2, v - u / w2, 0.5 * acc, u / 6.0};
    const LipmPiece piece = AxisTrajectory::piece_from_state(w, j * period, x, v, zmp);
    out.axes[static_cast<std::size_t>(a)].trajectory.add_piece(piece);
    const AxisSample end = evaluate_piece(piece, w, period);
    const double gap = std::max(std::abs(end.position - next(0, a)), std::abs(end.velocity - next(1, a)) / w);
    if (!(gap <= mismatch)) mismatch = gap;  // a NaN sticks
  }
  return next;
}

}  // namespace pedilab

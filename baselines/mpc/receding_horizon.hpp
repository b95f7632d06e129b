#pragma once
// The parts of an interval's receding-horizon loop both mpc planners share (mpc_planner.hpp,
// herdt_planner.hpp): where the loop starts from, the test of whether the foot lifts at t = 0, and
// the application of one period's jerk as exact LIPM pieces.

#include <Eigen/Core>

#include "baselines/mpc/cart_table_prediction.hpp"
#include "core/planning/interval_plan.hpp"
#include "core/planning/planner.hpp"

namespace pedilab {

// The cart-table state of both axes (columns x, y; rows position, velocity, acceleration) an
// interval starts from: the request's COM position and velocity, exactly, and the acceleration
// the previous interval ended with (0 without one: the ZMP under the COM).
Eigen::Matrix<double, 3, 2> initial_cart_table_state(const PlanRequest& request);

// Whether the foot lifts at t = 0 by the contract's rule (finish_interval): the ZMP `zmp` is in
// the support sole's range on both axes already.
bool starts_in_support_sole(const IntervalPlan& plan, const Eigen::Vector2d& zmp, const SoleGeometry& sole);

// Applies the jerk of period j (of length `period`, from state X) to both axes: appends each
// axis's exact LIPM piece (the cart-table COM within the period, its ZMP x - x''/w^2, cubic) to
// out's trajectories and returns the discrete model's next state. `mismatch` keeps the largest gap
// between a piece's end and that state (position, velocity / w; a NaN sticks).
Eigen::Matrix<double, 3, 2> apply_period_jerk(const CartTablePrediction& prediction, double omega, int j,
                                              double period, const Eigen::Matrix<double, 3, 2>& X,
                                              const Eigen::Vector2d& jerk, IntervalPlan& out, double& mismatch);

}  // namespace pedilab

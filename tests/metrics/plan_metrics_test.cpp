// The plan metrics on hand-made trajectories: boundary gaps on the trajectory against the relaxed
// values, seam jumps, COM jerk RMS, the capture-point goal gap, the touchdown speed.
#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "core/metrics/plan_metrics.hpp"
#include "tests/metrics/hand_plans.hpp"

namespace pedilab {
namespace {

using test::hand_interval;
using test::hand_step;
using test::kHandOmega;
using test::kHandSole;
using test::zmp_piece;

TEST(PlanMetrics, ZmpEndGapsAreReadOffTheTrajectoryBesideTheRelaxedOnes) {
  // The paper's ZMP (10): xZ(t) = xZT + (xZ0 - xZT) e^{-beta w t}. The planner met its relaxed
  // xZ0 and xZT exactly; the trajectory ends short of xZT by (xZ0 - xZT) e^{-beta w T}.
  const double xZ0 = 0.03, xZT = -0.02, beta = 0.5, T = 0.7;
  LipmPiece x = zmp_piece(0.0, {xZT, 0, 0, 0});
  x.exp_amplitude = xZ0 - xZT;
  x.exp_rate = beta;
  IntervalPlan plan = hand_step(T, 0.0, x, zmp_piece(0.0, {}));
  AxisPlan& axis = plan.axes[0];
  axis.problem.desired.zmp_start = xZ0;
  axis.problem.desired.zmp_end = xZT;
  axis.planned.zmp_start = xZ0;
  axis.planned.zmp_end = xZT;
  const PlanMetrics m = compute_plan_metrics(std::vector<IntervalPlan>{plan}, kHandSole);
  const AxisPlanMetrics& a = m.axes[0];
  EXPECT_EQ(a.relaxed_zmp_end_gap_max.step, 0.0);
  EXPECT_EQ(a.relaxed_zmp_start_gap_max.step, 0.0);
  EXPECT_NEAR(a.zmp_start_gap_max.step, 0.0, 1e-15);
  EXPECT_NEAR(a.zmp_end_gap_max.step, (xZ0 - xZT) * std::exp(-beta * kHandOmega * T), 1e-15);
  EXPECT_EQ(a.zmp_end_gap_max.stay, 0.0) << "no stay interval";
}

TEST(PlanMetrics, SeamJumpsOfTheZmpAndTheComAcceleration) {
  // The COM rests at 0.01 over its ZMP, then the ZMP jumps to -0.02 under the resting COM: the
  // acceleration w^2 (x - zmp) jumps from 0 to w^2 * 0.03.
  const double w = kHandOmega;
  const std::vector<IntervalPlan> plans{
      hand_interval(0.5, zmp_piece(0.0, {0.01, 0, 0, 0}), zmp_piece(0.0, {})),
      hand_interval(0.5, AxisTrajectory::piece_from_state(w, 0.0, 0.01, 0.0, {-0.02, 0, 0, 0}), zmp_piece(0.0, {}))};
  const PlanMetrics m = compute_plan_metrics(plans, kHandSole);
  EXPECT_NEAR(m.axes[0].zmp_seam_jump_max, 0.03, 1e-15);
  EXPECT_NEAR(m.axes[0].com_acceleration_seam_jump_max, w * w * 0.03, 1e-12);
  EXPECT_EQ(m.axes[1].zmp_seam_jump_max, 0.0);
  EXPECT_EQ(m.axes[1].com_acceleration_seam_jump_max, 0.0);
}

TEST(PlanMetrics, ComJerkRmsOfTheHomogeneousAndTheCubicPart) {
  // x = C1 e^{w t} with the ZMP at 0: x''' = C1 w^3 e^{w t}, so over [0, T]
  // integral x'''^2 = C1^2 w^6 (e^{2 w T} - 1) / (2 w). The cubic ZMP c3 t^3 with C1 = C2 = 0
  // (x = p + p''/w^2) has x''' = 6 c3.
  const double C1 = 0.002, T = 0.6, c3 = 0.7, w = kHandOmega;
  const std::vector<IntervalPlan> plans{hand_interval(T, zmp_piece(0.0, {}, C1), zmp_piece(0.0, {0, 0, 0, c3}))};
  const PlanMetrics m = compute_plan_metrics(plans, kHandSole);
  const double integral = C1 * C1 * std::pow(w, 6) * (std::exp(2.0 * w * T) - 1.0) / (2.0 * w);
  EXPECT_NEAR(m.axes[0].com_jerk_rms, std::sqrt(integral / T), 1e-10 * std::sqrt(integral / T));
  EXPECT_NEAR(m.axes[1].com_jerk_rms, 6.0 * c3, 1e-12);
}

TEST(PlanMetrics, CapturePointAndComGoalGaps) {
  // x = C1 e^{w t}: at T, x = v / w = C1 e^{w T}, so the capture point x + v/w is 2 C1 e^{w T};
  // the desired goal is at rest at the origin (dxGT = dvT = 0). y: at rest at 0.01, desired 0.
  const double C1 = 0.001, T = 0.5, w = kHandOmega;
  IntervalPlan plan = hand_interval(T, zmp_piece(0.0, {}, C1), zmp_piece(0.0, {0.01, 0, 0, 0}));
  const PlanMetrics m = compute_plan_metrics(std::vector<IntervalPlan>{plan}, kHandSole);
  const double x = C1 * std::exp(w * T);
  EXPECT_NEAR(m.axes[0].com_goal_gap_max, x, 1e-15);
  EXPECT_NEAR(m.axes[0].velocity_goal_gap_max, w * x, 1e-14);
  EXPECT_NEAR(m.axes[0].dcm_goal_gap_max, 2.0 * x, 1e-15);
  EXPECT_NEAR(m.axes[1].dcm_goal_gap_max, 0.01, 1e-15);
  EXPECT_NEAR(m.com_goal_gap_max, std::hypot(x, 0.01), 1e-15);
}

TEST(PlanMetrics, TheSwingOfEq27And28LandsAtRest) {
  IntervalPlan plan = hand_step(0.7, 0.2, zmp_piece(0.0, {}), zmp_piece(0.0, {}));
  plan.swing.target = plan.swing.start + Eigen::Vector3d(0.05, 0.0, 0.0);
  const PlanMetrics m = compute_plan_metrics(std::vector<IntervalPlan>{plan}, kHandSole);
  EXPECT_LT(m.swing_touchdown_speed_max, 1e-15);
  // velocity() is the derivative of position() along the swing.
  for (double t : {0.25, 0.45, 0.6}) {
    const double h = 1e-6;
    const Eigen::Vector3d numeric = (plan.swing.position(t + h) - plan.swing.position(t - h)) / (2.0 * h);
    EXPECT_LT((plan.swing.velocity(t) - numeric).norm(), 1e-8) << "t = " << t;
  }
  EXPECT_GT(plan.swing.velocity(0.45).norm(), 0.1) << "it does move";
  EXPECT_EQ(plan.swing.velocity(0.1).norm(), 0.0) << "before lift-off";
}

}  // namespace
}  // namespace pedilab

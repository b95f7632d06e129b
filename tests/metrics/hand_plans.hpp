#pragma once
// Hand-made plans for the metrics tests: intervals whose trajectories are given piece by piece, so
// that every figure has an analytic value. Feet at y = +-0.05 with 0.1 x 0.06 m soles: the hull of
// both soles is the rectangle x in [-0.05, 0.05], y in [-0.08, 0.08].

#include <array>
#include <vector>

#include "core/planning/interval_plan.hpp"

namespace pedilab::test {

inline constexpr double kHandOmega = 5.8;
inline const SoleGeometry kHandSole{0.1, 0.06};

inline LipmPiece zmp_piece(double t0, const std::array<double, 4>& poly, double C1 = 0.0) {
  LipmPiece p;
  p.t0 = t0;
  p.zmp_poly = poly;
  p.C1 = C1;
  return p;
}

// A stay interval of length T (double support) with one piece per axis.
inline IntervalPlan hand_interval(double T, const LipmPiece& x, const LipmPiece& y) {
  IntervalPlan plan;
  plan.command.foot = StepFoot::Stay;
  plan.T = T;
  plan.omega = kHandOmega;
  plan.start.feet.left = {0.0, 0.05, 0.0};
  plan.start.feet.right = {0.0, -0.05, 0.0};
  plan.feet_end = plan.start.feet;
  plan.axes[0].trajectory.reset(kHandOmega, T);
  plan.axes[0].trajectory.add_piece(x);
  plan.axes[1].trajectory.reset(kHandOmega, T);
  plan.axes[1].trajectory.add_piece(y);
  return plan;
}

// The same interval kicking with the left foot, which lifts at Ts and lands where it stood.
inline IntervalPlan hand_step(double T, double Ts, const LipmPiece& x, const LipmPiece& y) {
  IntervalPlan plan = hand_interval(T, x, y);
  plan.command.foot = StepFoot::Left;
  plan.lift_off_time = Ts;
  plan.swing.active = true;
  plan.swing.foot = StepFoot::Left;
  plan.swing.start = plan.swing.target = plan.start.feet.left;
  plan.swing.lift_off = Ts;
  plan.swing.duration = T;
  plan.swing.height = 0.02;
  return plan;
}

}  // namespace pedilab::test

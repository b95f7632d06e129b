// Boundary gaps, seam jumps, jerk and touchdown figures of a plan, read off its trajectories.
#include "core/metrics/plan_metrics.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include <fmt/format.h>

#include "core/metrics/lipm_zmp_margin.hpp"
#include "core/metrics/scalar_search.hpp"

namespace pedilab {

namespace {

constexpr double kJerkCell = 0.01;  // [s]: jerk is smooth within a piece; 5 nodes per 10 ms

void raise(double& target, double value) {
  if (!std::isfinite(value)) throw std::domain_error(fmt::format("plan metrics: a figure is {}", value));
  target = std::max(target, value);
}

void raise(GapByKind& gap, bool stepping, double value) { raise(stepping ? gap.step : gap.stay, value); }

// Integral of the COM jerk squared over one axis of one interval, piece by piece.
double jerk_squared_integral(const AxisTrajectory& trajectory) {
  const auto& pieces = trajectory.pieces();
  double sum = 0.0;
  for (std::size_t i = 0; i < pieces.size(); ++i) {
    const LipmPiece& piece = pieces[i];
    const double end = (i + 1 < pieces.size() ? pieces[i + 1].t0 : trajectory.duration()) - piece.t0;
    const auto jerk_squared = [&](double tau) {
      const double j = evaluate_piece(piece, trajectory.omega(), tau).jerk;
      return j * j;
    };
    sum += composite_gauss_legendre5(jerk_squared, 0.0, end, kJerkCell);
  }
  return sum;
}

}  // namespace

PlanMetrics compute_plan_metrics(std::span<const IntervalPlan> plans, const SoleGeometry& sole) {
  PlanMetrics m;
  std::array<double, 2> jerk_squared{};
  for (std::size_t k = 0; k < plans.size(); ++k) {
    const IntervalPlan& plan = plans[k];
    const bool stepping = plan.command.foot != StepFoot::Stay;
    m.duration += plan.T;
    m.solver_iterations += plan.diagnostics.iterations;
    if (!plan.diagnostics.zmp_entered_support) m.lift_off_fallbacks.push_back(static_cast<int>(k));
    if (plan.diagnostics.status != SolveStatus::Solved) m.unsolved_intervals.push_back(static_cast<int>(k));
    Eigen::Vector2d goal_gap;
    for (std::size_t a = 0; a < 2; ++a) {
      const AxisPlan& axis = plan.axes[a];
      const AxisTrajectory& trajectory = axis.trajectory;
      const BoundaryValues& want = axis.problem.desired;
      const AxisSample start = trajectory.evaluate(0.0);
      const AxisSample end = trajectory.evaluate(plan.T);  // the last piece's end: the limit T-
      const double w = trajectory.omega();
      AxisPlanMetrics& am = m.axes[a];
      goal_gap(static_cast<Eigen::Index>(a)) = end.position - want.com_end;
      raise(am.com_goal_gap_max, std::abs(end.position - want.com_end));
      raise(am.velocity_goal_gap_max, std::abs(end.velocity - want.velocity_end));
      raise(am.dcm_goal_gap_max, std::abs(end.position + end.velocity / w - (want.com_end + want.velocity_end / w)));
      raise(am.zmp_start_gap_max, stepping, std::abs(start.zmp - want.zmp_start));
      raise(am.zmp_end_gap_max, stepping, std::abs(end.zmp - want.zmp_end));
      raise(am.relaxed_zmp_start_gap_max, stepping, std::abs(axis.planned.zmp_start - want.zmp_start));
      raise(am.relaxed_zmp_end_gap_max, stepping, std::abs(axis.planned.zmp_end - want.zmp_end));
      if (k + 1 < plans.size()) {
        const AxisSample next = plans[k + 1].axes[a].trajectory.evaluate(0.0);
        raise(am.zmp_seam_jump_max, std::abs(next.zmp - end.zmp));
        raise(am.com_acceleration_seam_jump_max, std::abs(next.acceleration - end.acceleration));
      }
      jerk_squared[a] += jerk_squared_integral(trajectory);
    }
    raise(m.com_goal_gap_max, goal_gap.norm());
    raise(m.swing_touchdown_speed_max, plan.swing.velocity(plan.T).norm());
  }
  for (std::size_t a = 0; a < 2; ++a) {
    raise(m.axes[a].com_jerk_rms, m.duration > 0.0 ? std::sqrt(jerk_squared[a] / m.duration) : 0.0);
  }
  m.zmp_margin = measure_lipm_margin(plans, sole);
  return m;
}

}  // namespace pedilab

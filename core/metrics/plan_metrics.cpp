#include "core/metrics/plan_metrics.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace pedilab {

namespace {

void raise(double& target, double value) { target = std::max(target, value); }

void raise(GapByKind& gap, bool stepping, double value) { raise(stepping ? gap.step : gap.stay, value); }

}  // namespace

PlanMetrics compute_plan_metrics(std::span<const IntervalPlan> plans,
                                 std::span<const TimedSample> samples) {
  PlanMetrics m;
  for (std::size_t k = 0; k < plans.size(); ++k) {
    const IntervalPlan& plan = plans[k];
    const bool stepping = plan.command.foot != StepFoot::Stay;
    m.duration += plan.T;
    m.solver_iterations += plan.diagnostics.iterations;
    if (!plan.diagnostics.zmp_entered_support) m.lift_off_fallbacks.push_back(static_cast<int>(k));
    if (plan.diagnostics.status != SolveStatus::Solved) m.unsolved_intervals.push_back(static_cast<int>(k));
    for (std::size_t a = 0; a < 2; ++a) {
      const AxisPlan& axis = plan.axes[a];
      const BoundaryValues& got = axis.planned;
      const BoundaryValues& want = axis.problem.desired;
      AxisPlanMetrics& am = m.axes[a];
      raise(am.com_goal_gap_max, std::abs(got.com_end - want.com_end));
      raise(am.velocity_goal_gap_max, std::abs(got.velocity_end - want.velocity_end));
      raise(am.zmp_start_gap_max, stepping, std::abs(got.zmp_start - want.zmp_start));
      raise(am.zmp_end_gap_max, stepping, std::abs(got.zmp_end - want.zmp_end));
      if (k + 1 < plans.size()) {
        const double end = axis.trajectory.zmp(plan.T);
        const double next = plans[k + 1].axes[a].trajectory.zmp(0.0);
        raise(am.zmp_seam_jump_max, std::abs(next - end));
      }
    }
  }
  m.zmp_margin_min = std::numeric_limits<double>::infinity();
  for (std::size_t i = 0; i < samples.size(); ++i) {
    const TimedSample& s = samples[i];
    if (s.zmp_margin < m.zmp_margin_min) {
      m.zmp_margin_min = s.zmp_margin;
      m.zmp_margin_min_time = s.t;
    }
    if (s.zmp_margin < 0.0 && i + 1 < samples.size()) m.time_outside_support += samples[i + 1].t - s.t;
  }
  if (samples.empty()) m.zmp_margin_min = 0.0;
  return m;
}

}  // namespace pedilab

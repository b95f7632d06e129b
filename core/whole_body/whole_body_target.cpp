// Whole-body targets from planned intervals, stretch by stretch, and their support regions.
#include "core/whole_body/whole_body_target.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <optional>
#include <stdexcept>

namespace pedilab {

SupportRegion support_region(const WholeBodyTarget& target, const SoleGeometry& sole) {
  if (target.phase == SupportPhase::Single) return sole_region(target.feet, target.support, sole);
  return double_support_region(target.feet, sole);
}

WholeBodyTarget plan_target(const IntervalPlan& plan, double local_t, double t, StepFoot pivot) {
  const PlanSample s = plan.sample(std::clamp(local_t, 0.0, plan.T));
  WholeBodyTarget target;
  target.t = t;
  target.com = s.com;
  target.feet = s.feet;
  target.left_orientation = heading_rotation(s.feet.left_yaw);
  target.right_orientation = heading_rotation(s.feet.right_yaw);
  target.trunk_orientation = heading_rotation(s.feet.heading());
  target.zmp = s.zmp;
  target.phase = s.single_support ? SupportPhase::Single : SupportPhase::Double;
  target.support = pivot;
  return target;
}

StepFoot interval_pivot(const IntervalPlan& plan, StepFoot previous) {
  return plan.swing.active ? other_foot(plan.swing.foot) : previous;
}

namespace {

// A smooth stretch [from, to] of an interval and its support phase (none: the plan's own phase at
// each sample, for a lift-off too close to the interval's end to split it).
struct Stretch {
  double from = 0.0;
  double to = 0.0;
  std::optional<SupportPhase> phase;
};

int stretches_of(const IntervalPlan& plan, std::array<Stretch, 2>& out) {
  const double Ts = plan.lift_off_time;
  if (!plan.swing.active) {
    out[0] = {0.0, plan.T, SupportPhase::Double};
    return 1;
  }
  if (Ts < kShortestStretch) {  // lifts at (or just after) the kick: single support throughout
    out[0] = {0.0, plan.T, SupportPhase::Single};
    return 1;
  }
  if (plan.T - Ts < kShortestStretch) {
    out[0] = {0.0, plan.T, std::nullopt};
    return 1;
  }
  out[0] = {0.0, Ts, SupportPhase::Double};
  out[1] = {Ts, plan.T, SupportPhase::Single};
  return 2;
}

}  // namespace

void sample_plan_targets(std::span<const IntervalPlan> plans, double max_step, std::vector<WholeBodyTarget>& out) {
  if (!(max_step > 0.0)) throw std::invalid_argument("sample_plan_targets: the sampling period must be > 0");
  if (plans.empty()) throw std::invalid_argument("plans: nothing to sample");
  out.clear();
  StepFoot pivot = StepFoot::Left;
  double start = 0.0;
  int stretch_index = 0;
  std::array<Stretch, 2> stretches;
  for (std::size_t k = 0; k < plans.size(); ++k) {
    const IntervalPlan& plan = plans[k];
    pivot = interval_pivot(plan, pivot);
    const int count = stretches_of(plan, stretches);
    for (int i = 0; i < count; ++i, ++stretch_index) {
      const Stretch& s = stretches[static_cast<std::size_t>(i)];
      const int steps = std::max(2, static_cast<int>(std::ceil((s.to - s.from) / max_step - 1e-9)));
      for (int j = 0; j <= steps; ++j) {
        const double local = j == steps ? s.to : s.from + (s.to - s.from) * j / steps;
        WholeBodyTarget target = plan_target(plan, local, start + local, pivot);
        if (s.phase) target.phase = *s.phase;  // a stretch's ends are its own one-sided limits
        target.interval = static_cast<int>(k);
        target.stretch = stretch_index;
        out.push_back(target);
      }
    }
    start += plan.T;
  }
}

}  // namespace pedilab

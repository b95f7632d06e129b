// Whole-body targets from planned intervals, and their support regions.
#include "core/wholebody/whole_body_target.hpp"

#include <stdexcept>

#include <fmt/format.h>

namespace pedilab {

SupportRegion support_region(const WholeBodyTarget& target, const SoleGeometry& sole) {
  if (target.phase == SupportPhase::Single) return SupportRegion::sole(target.feet.of(target.support).head<2>(), sole);
  return SupportRegion::hull_of_soles(target.feet.left.head<2>(), target.feet.right.head<2>(), sole);
}

void whole_body_targets(std::span<const IntervalPlan> plans, std::span<const TimedSample> samples,
                        std::vector<WholeBodyTarget>& out) {
  // The pivot of each interval: its non-kicking foot; a stay interval keeps the one before it.
  std::vector<StepFoot> support(plans.size(), StepFoot::Left);
  StepFoot pivot = StepFoot::Left;
  for (std::size_t k = 0; k < plans.size(); ++k) {
    if (plans[k].swing.active) pivot = other_foot(plans[k].swing.foot);
    support[k] = pivot;
  }
  out.resize(samples.size());
  for (std::size_t i = 0; i < samples.size(); ++i) {
    const TimedSample& s = samples[i];
    if (s.interval < 0 || static_cast<std::size_t>(s.interval) >= plans.size()) {
      throw std::invalid_argument(fmt::format("samples[{}]: interval {} is not one of the {} plans", i, s.interval,
                                              plans.size()));
    }
    WholeBodyTarget& target = out[i];
    target.t = s.t;
    target.com = s.plan.com;
    target.feet = s.plan.feet;
    target.zmp = s.plan.zmp;
    target.phase = s.plan.single_support ? SupportPhase::Single : SupportPhase::Double;
    target.support = support[static_cast<std::size_t>(s.interval)];
  }
}

void sample_plan_targets(std::span<const IntervalPlan> plans, double dt, std::vector<WholeBodyTarget>& out) {
  if (plans.empty()) throw std::invalid_argument("plans: nothing to sample");
  std::vector<TimedSample> samples;
  sample_plans(plans, dt, SoleGeometry{}, samples);  // the planned ZMP's margin is not used here
  whole_body_targets(plans, samples, out);
}

}  // namespace pedilab

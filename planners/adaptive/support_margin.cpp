#include "planners/adaptive/support_margin.hpp"

#include <algorithm>

namespace pedilab {

IntervalSupport interval_support(const IntervalPlan& plan, const PlannerSettings& settings) {
  const Feet& feet = plan.start.feet;
  IntervalSupport s;
  s.double_support = double_support_region(feet, settings.sole);
  s.stepping = plan.command.foot != StepFoot::Stay;
  s.duration = plan.T;
  s.fallback_lift_off = settings.fallback_lift_off_share * plan.T;
  if (s.stepping) {
    const StepFoot support = other_foot(plan.command.foot);
    s.support_sole = sole_region(feet, support, settings.sole);
    for (int a = 0; a < 2; ++a) s.sole_ranges[static_cast<std::size_t>(a)] = sole_range_of(feet, support, settings.sole, a);
  }
  return s;
}

LiftOff lift_off_from_entries(const IntervalSupport& support, const std::array<std::optional<double>, 2>& entries) {
  if (!support.stepping) return {0.0, true};
  LiftOff out;
  for (int a = 0; a < 2; ++a) {
    const auto& entry = entries[static_cast<std::size_t>(a)];
    if (!entry) {
      out.entered = false;
    } else if (*entry > out.time) {
      out.time = *entry;
      out.entering_axis = a;
    }
  }
  if (!out.entered) return {support.fallback_lift_off, false, -1};
  return out;
}

double predicted_support_margin(const PlanarExponentialZmp& zmp, const IntervalSupport& support,
                                const LiftOff& lift_off) {
  const Eigen::Vector2d end = zmp.at(support.duration);
  const double at_start = support.double_support.signed_distance(zmp.start);
  if (!support.stepping) return std::min(at_start, support.double_support.signed_distance(end));
  const Eigen::Vector2d lift = zmp.at(lift_off.time);
  double margin = std::min(at_start, support.double_support.signed_distance(lift));
  if (lift_off.time < support.duration) margin = std::min(margin, support.support_sole.signed_distance(end));
  if (lift_off.entering_axis < 0) return std::min(margin, support.support_sole.signed_distance(lift));
  // The entering axis is on the sole's edge (to rounding, snapped onto it): the rule's zero is not
  // counted, a negative distance (the other axis outside) is.
  const auto a = static_cast<std::size_t>(lift_off.entering_axis);
  Eigen::Vector2d on_edge = lift;
  on_edge(lift_off.entering_axis) = std::clamp(lift(lift_off.entering_axis), support.sole_ranges[a].lower,
                                               support.sole_ranges[a].upper);
  const double at_lift = support.support_sole.signed_distance(on_edge);
  return at_lift < 0.0 ? std::min(margin, at_lift) : margin;
}

}  // namespace pedilab

#include "core/stepping/step_limits.hpp"

#include <algorithm>
#include <cmath>

namespace pedilab {

double step_reach(double leg_reach, double com_height) {
  return com_height >= leg_reach ? 0.0 : 2.0 * std::sqrt(leg_reach * leg_reach - com_height * com_height);
}

StepLimits step_limits(const SteppingSettings& s, const SteppingInput& in, double height, double min_gap,
                       double reach_share) {
  StepLimits l;
  l.stance = in.feet.of(other_foot(in.commanded.foot)).head<2>();
  l.outward = in.commanded.foot == StepFoot::Left ? 1.0 : -1.0;
  l.min_width = s.sole.width + min_gap;
  l.reach = reach_share * step_reach(s.leg_reach, height);
  return l;
}

bool clip_step(const StepLimits& l, Eigen::Vector2d& target) {
  const Eigen::Vector2d d = target - l.stance;
  const double lateral = std::clamp(l.outward * d.y(), l.min_width, l.reach);
  const double forward_reach = std::sqrt(std::max(l.reach * l.reach - lateral * lateral, 0.0));
  const double forward = std::clamp(d.x(), -forward_reach, forward_reach);
  target = l.stance + Eigen::Vector2d(forward, l.outward * lateral);
  return forward != d.x() || lateral != l.outward * d.y();
}

}  // namespace pedilab

#include "core/stepping/step_limits.hpp"

#include <algorithm>
#include <cmath>

#include <Eigen/Geometry>

#include "core/planning/settings.hpp"

namespace pedilab {

double step_reach(double leg_reach, double com_height) {
  return com_height >= leg_reach ? 0.0 : 2.0 * std::sqrt(leg_reach * leg_reach - com_height * com_height);
}

StepLimits step_limits(const SteppingSettings& s, const SteppingInput& in, double height, double min_gap,
                       double reach_share) {
  StepLimits l;
  const StepFoot stance = other_foot(in.commanded.foot);
  l.stance = in.feet.of(stance).head<2>();
  l.yaw = in.feet.yaw_of(stance) + 0.5 * yaw_difference(in.commanded.yaw, in.feet.yaw_of(stance));
  l.outward = in.commanded.foot == StepFoot::Left ? 1.0 : -1.0;
  l.min_width = min_stance_width(s.narrowest_stance, s.sole) + min_gap;
  l.reach = reach_share * step_reach(s.leg_reach, height);
  return l;
}

bool clip_step(const StepLimits& l, Eigen::Vector2d& target) {
  const Eigen::Rotation2Dd frame(l.yaw);
  const Eigen::Vector2d d = frame.inverse() * (target - l.stance);
  const double lateral = std::clamp(l.outward * d.y(), l.min_width, l.reach);
  const double forward_reach = std::sqrt(std::max(l.reach * l.reach - lateral * lateral, 0.0));
  const double forward = std::clamp(d.x(), -forward_reach, forward_reach);
  const bool moved = forward != d.x() || lateral != l.outward * d.y();
  // A target within the limits is left to the bit (the frame's round trip would move it by an ulp).
  if (moved) target = l.stance + frame * Eigen::Vector2d(forward, l.outward * lateral);
  return moved;
}

}  // namespace pedilab

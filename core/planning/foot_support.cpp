#include "core/planning/foot_support.hpp"

namespace pedilab {

SupportRegion sole_region(const Feet& feet, StepFoot foot, const SoleGeometry& sole) {
  return SupportRegion::sole(feet.of(foot).head<2>(), sole, feet.yaw_of(foot));
}

SupportRegion double_support_region(const Feet& feet, const SoleGeometry& sole) {
  return SupportRegion::hull_of_soles(feet.left.head<2>(), feet.right.head<2>(), sole, feet.left_yaw, feet.right_yaw);
}

Range sole_range_of(const Feet& feet, StepFoot foot, const SoleGeometry& sole, int axis) {
  return sole_range(feet.of(foot)(axis), sole, axis, feet.yaw_of(foot));
}

}  // namespace pedilab

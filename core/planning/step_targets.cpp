#include "core/planning/step_targets.hpp"

namespace pedilab {

DesiredZmpEnds desired_zmp_ends(const StepCommand& c, const Feet& feet) {
  if (c.foot == StepFoot::Stay) return {c.target.head<2>(), c.target.head<2>()};
  return {feet.of(c.foot).head<2>(), feet.of(other_foot(c.foot)).head<2>()};
}

BoundaryValues desired_boundary(const StepCommand& c, const PlannerState& s, int axis) {
  const DesiredZmpEnds zmp = desired_zmp_ends(c, s.feet);
  BoundaryValues d;
  d.zmp_start = zmp.start(axis);
  d.zmp_end = zmp.end(axis);
  // (23): midway between the landing point and the support foot (S: the COM target itself).
  d.com_end = c.foot == StepFoot::Stay ? c.target(axis) : 0.5 * (c.target(axis) + zmp.end(axis));
  d.velocity_end = c.alpha(axis) * (d.com_end - s.com.position(axis)) / c.T;  // (24)
  return d;
}

}  // namespace pedilab

#pragma once
// What the whole-body layer is asked to realise at one instant, whichever planner made it: the
// COM, both sole centres, the planned ZMP and the support phase. Built from the planner contract's
// IntervalPlan / PlanSample only, and sampled for the whole-body check stretch by stretch.

#include <span>
#include <vector>

#include <Eigen/Core>
#include <Eigen/Geometry>

#include "core/geometry/support_region.hpp"
#include "core/planning/interval_plan.hpp"
#include "core/planning/state.hpp"

namespace pedilab {

enum class SupportPhase { Double, Single };

struct WholeBodyTarget {
  double t = 0.0;                                   // [s], from the start of the motion
  Eigen::Vector3d com = Eigen::Vector3d::Zero();    // world [m]
  Feet feet;                                        // sole centres, z = 0 on the ground
  // Orientation targets, world frame: identity is a level sole facing +x and an upright trunk. The
  // plan turns each sole by its foot's yaw and the trunk to the feet's heading (Feet::heading); a
  // stabiliser tilts a stance sole in the foot's frame (foot damping control).
  Eigen::Quaterniond left_orientation = Eigen::Quaterniond::Identity();
  Eigen::Quaterniond right_orientation = Eigen::Quaterniond::Identity();
  Eigen::Quaterniond trunk_orientation = Eigen::Quaterniond::Identity();
  Eigen::Vector2d zmp = Eigen::Vector2d::Zero();    // planned ZMP [m]
  SupportPhase phase = SupportPhase::Double;
  // Single support: the foot on the ground. Double support: the foot that supports the stance
  // this instant belongs to (the interval's non-kicking foot; for a stay interval, the support
  // foot of the interval before it, the left foot if none), so the pivot of eq. (30) never
  // changes in the middle of a stance.
  StepFoot support = StepFoot::Left;
  int interval = 0;  // the interval the target belongs to
  // The smooth stretch it belongs to (sample_plan_targets): the joint trajectory is
  // differentiated within a stretch only, so a jump at a seam or a lift-off is never smeared.
  int stretch = 0;

  const Eigen::Quaterniond& orientation_of(StepFoot foot) const {
    return foot == StepFoot::Left ? left_orientation : right_orientation;
  }
  Eigen::Quaterniond& orientation_of(StepFoot foot) { return foot == StepFoot::Left ? left_orientation : right_orientation; }
};

// The support region of a target: the hull of both soles in double support, the support sole in
// single support.
SupportRegion support_region(const WholeBodyTarget& target, const SoleGeometry& sole);

// The target of `plan` at local time `local_t` (clamped to [0, T]); `t` is the global time it
// stands for, `pivot` the foot that supports the stance (interval_pivot), the phase the plan's.
WholeBodyTarget plan_target(const IntervalPlan& plan, double local_t, double t, StepFoot pivot);

// The pivot of an interval given the one before: its non-kicking foot; a stay interval keeps it.
StepFoot interval_pivot(const IntervalPlan& plan, StepFoot previous);

// The whole-body check's sampling period [s]: the inverse-dynamics violation integral of the
// shipped scenarios moves by less than 10 % when it is halved (docs/metrics.md, "Metrics").
inline constexpr double kWholeBodySamplePeriod = 0.0025;
// A lift-off closer than this to an end of its interval does not split it [s].
inline constexpr double kShortestStretch = 0.002;

// Targets of the whole-body check. Each interval is cut into its smooth stretches, [0, Ts] in
// double support and [Ts, T] in single support (one stretch [0, T] for S intervals; for a
// lift-off within kShortestStretch of the start, single support from 0; within kShortestStretch
// of the end, the plan's phase sample by sample), each sampled uniformly at its own ends and at most
// `max_step` apart (at least two steps). So every seam and lift-off has two targets at the same
// time, the left and the right limit, of consecutive stretches. Targets carry their interval and
// stretch (numbered over the motion). Refuses max_step <= 0 and an empty plan with
// std::invalid_argument. `out` is resized.
void sample_plan_targets(std::span<const IntervalPlan> plans, double max_step, std::vector<WholeBodyTarget>& out);

}  // namespace pedilab

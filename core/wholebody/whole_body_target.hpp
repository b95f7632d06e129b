#pragma once
// What the whole-body layer is asked to realise at one instant, whichever planner made it: the
// COM, both sole centres, the planned ZMP and the support phase. Built from the planner contract's
// IntervalPlan / PlanSample only.

#include <span>
#include <vector>

#include <Eigen/Core>

#include "core/geometry/support_region.hpp"
#include "core/planning/interval_plan.hpp"
#include "core/planning/state.hpp"
#include "core/planning/trajectory_sampling.hpp"

namespace pedilab {

enum class SupportPhase { Double, Single };

struct WholeBodyTarget {
  double t = 0.0;                                   // [s], from the start of the motion
  Eigen::Vector3d com = Eigen::Vector3d::Zero();    // world [m]
  Feet feet;                                        // sole centres, z = 0 on the ground; soles level, no yaw
  Eigen::Vector2d zmp = Eigen::Vector2d::Zero();    // planned ZMP [m]
  SupportPhase phase = SupportPhase::Double;
  // Single support: the foot on the ground. Double support: the foot that supports the stance
  // this instant belongs to (the interval's non-kicking foot; for a stay interval, the support
  // foot of the interval before it, the left foot if none), so the pivot of eq. (30) never
  // changes in the middle of a stance.
  StepFoot support = StepFoot::Left;
};

// The support region of a target: the hull of both soles in double support, the support sole in
// single support.
SupportRegion support_region(const WholeBodyTarget& target, const SoleGeometry& sole);

// Targets for the samples sample_plans made of `plans` (the rows of trajectory.csv: every dt and
// every interval seam; a seam belongs to the interval that starts there). `out` is resized.
void whole_body_targets(std::span<const IntervalPlan> plans, std::span<const TimedSample> samples,
                        std::vector<WholeBodyTarget>& out);

// sample_plans(plans, dt) followed by whole_body_targets. Refuses dt <= 0 and an empty plan with
// std::invalid_argument.
void sample_plan_targets(std::span<const IntervalPlan> plans, double dt, std::vector<WholeBodyTarget>& out);

}  // namespace pedilab

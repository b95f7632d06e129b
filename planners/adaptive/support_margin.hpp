#pragma once
// The support margin of the paper's ZMP (10) over one interval, predicted exactly from its two
// ends and the lift-off time, without sampling:
// - both axes share the factor e^{-beta w t}, so the planar ZMP moves along the straight segment
//   from (xZ0, yZ0) toward (xZT, yZT);
// - the signed distance to a convex region (positive inside) is a concave function of the point,
//   so along a segment it is least at one of the segment's ends;
// - an interval has at most two phases with a fixed region each (IntervalPlan::support_region):
//   the hull of both soles until lift-off Ts, the support sole after it.
// So the least margin is the least of the signed distances at t = 0, Ts (in the hull), Ts and T
// (in the sole), but for one contact that belongs to the lift-off rule, not to the weights: when
// the ZMP enters the support sole at Ts > 0, finish_interval lifts the foot as the later axis
// reaches the sole's edge, so the ZMP is on that edge at Ts for every candidate. That zero is not
// counted; what is counted at Ts is the other axis, which may have left the sole again by then.
// The candidates are thus compared on how deep the ZMP starts in the hull, how deep it is in the
// hull at lift-off, how deep it ends in the sole, and whether it is in the sole at all.

#include <array>
#include <cmath>
#include <optional>

#include <Eigen/Core>

#include "core/geometry/support_region.hpp"
#include "core/planning/interval_plan.hpp"
#include "core/planning/settings.hpp"

namespace pedilab {

// The regions of one interval, fixed once its command and feet are known (after begin_interval).
struct IntervalSupport {
  SupportRegion double_support;       // the hull of both soles, until lift-off
  SupportRegion support_sole;         // L/R steps: the support sole, after lift-off
  std::array<Range, 2> sole_ranges;   // the support sole per axis: the lift-off rule's entry test
  bool stepping = false;              // false for S intervals (double support throughout)
  double duration = 0.0;              // T
  double fallback_lift_off = 0.0;     // Ts when the ZMP never enters the support sole
};

IntervalSupport interval_support(const IntervalPlan& plan, const PlannerSettings& settings);

// The ZMP (10) of both axes: target + (start - target) e^{-rate t}, rate = beta omega.
struct PlanarExponentialZmp {
  Eigen::Vector2d start = Eigen::Vector2d::Zero();   // (xZ0, yZ0)
  Eigen::Vector2d target = Eigen::Vector2d::Zero();  // (xZT, yZT)
  double rate = 0.0;
  Eigen::Vector2d at(double t) const { return target + (start - target) * std::exp(-rate * t); }
};

struct LiftOff {
  double time = 0.0;       // Ts (0 for S intervals)
  bool entered = true;     // false: the ZMP never entered the support sole, Ts is the fallback
  int entering_axis = -1;  // the axis whose entry is Ts > 0 (on the sole's edge there); -1: none
};

// finish_interval's rule from each axis's first entry into the support sole (nullopt: never):
// the later entry, or the fallback time if an axis never enters.
LiftOff lift_off_from_entries(const IntervalSupport& support, const std::array<std::optional<double>, 2>& entries);

// The least signed distance [m] of the ZMP to the support region over [0, T], the lift-off rule's
// own edge contact excepted (see the top of this file). Exact: four signed distances at most.
double predicted_support_margin(const PlanarExponentialZmp& zmp, const IntervalSupport& support,
                                const LiftOff& lift_off);

}  // namespace pedilab

#pragma once
// LIPM-level metrics of a planned sequence, the same for every planner: read off each interval's
// actual trajectory (the ZMP at 0+ and T-, the COM state at T-, the seams between intervals),
// beside the planner's own relaxed boundary values (AxisPlan::planned), and the planned ZMP's
// support margin on the closed forms (core/metrics/lipm_zmp_margin.hpp). Per axis where the
// quantity is per axis; "max" is over the intervals.

#include <array>
#include <span>
#include <vector>

#include "core/metrics/margin_figures.hpp"
#include "core/geometry/support_region.hpp"
#include "core/planning/interval_plan.hpp"

namespace pedilab {

// A largest gap, separately for stepping (L/R) and staying (S) intervals.
struct GapByKind {
  double step = 0.0;
  double stay = 0.0;
};

struct AxisPlanMetrics {
  double com_goal_gap_max = 0.0;       // max |x(T-) - dxGT| [m]
  double velocity_goal_gap_max = 0.0;  // max |v(T-) - dvT| [m/s]
  // The divergent component of motion (capture point) xi = x + v / omega at T- against the one
  // the desired goal state implies, dxGT + dvT / omega (omega of the interval) [m]: where the
  // COM would come to rest, the part of the goal error the next interval cannot undo for free.
  double dcm_goal_gap_max = 0.0;
  GapByKind zmp_start_gap_max;         // max |zmp(0+) - dxZ0| on the trajectory [m]
  GapByKind zmp_end_gap_max;           // max |zmp(T-) - dxZT| on the trajectory [m]
  // The planner's relaxed boundary values xZ0, xZT against the desired ones (AxisPlan::planned:
  // for the paper's ZMP function (10) xZT is the value the ZMP decays toward, not zmp(T)) [m].
  GapByKind relaxed_zmp_start_gap_max;
  GapByKind relaxed_zmp_end_gap_max;
  double zmp_seam_jump_max = 0.0;               // max |zmp_{k+1}(0+) - zmp_k(T-)| [m]
  double com_acceleration_seam_jump_max = 0.0;  // max |x''_{k+1}(0+) - x''_k(T-)| [m/s^2]
  // sqrt(integral of x'''^2 dt / duration) over the interiors of the intervals, x''' =
  // w^2 (x' - zmp') in closed form, 5-point Gauss-Legendre on cells of at most 10 ms per piece
  // [m/s^3]. The seams' jumps are the two metrics above, not jerk.
  double com_jerk_rms = 0.0;
};

struct PlanMetrics {
  std::array<AxisPlanMetrics, 2> axes;  // x, y
  double com_goal_gap_max = 0.0;        // max horizontal distance of x(T-), y(T-) from the goal [m]
  double duration = 0.0;                // [s]
  // The planned ZMP's signed margin to the support region (positive inside), exact on the
  // closed forms (core/metrics/lipm_zmp_margin.hpp).
  MarginFigures zmp_margin;
  // Speed of the swing foot at landing, |d/dt foot(T-)| of eq. (27)-(28) [m/s]: zero by
  // construction of that profile, a check on every planner's swing.
  double swing_touchdown_speed_max = 0.0;
  std::vector<int> lift_off_fallbacks;  // intervals whose ZMP never entered the support sole
  std::vector<int> unsolved_intervals;  // intervals whose solver did not report Solved
  int solver_iterations = 0;            // summed over all intervals
};

// Throws std::domain_error if a trajectory is not finite where the metrics read it.
PlanMetrics compute_plan_metrics(std::span<const IntervalPlan> plans, const SoleGeometry& sole);

}  // namespace pedilab

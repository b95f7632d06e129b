#pragma once
// LIPM-level metrics of a planned sequence, the same for every planner: how far the relaxation
// moved the goal state and the ZMP ends from their desired values, the ZMP jumps at seams, and
// the planned ZMP's margin to the support region.

#include <array>
#include <span>
#include <vector>

#include "core/planning/interval_plan.hpp"
#include "core/planning/trajectory_sampling.hpp"

namespace pedilab {

// A largest gap, separately for stepping (L/R) and staying (S) intervals.
struct GapByKind {
  double step = 0.0;
  double stay = 0.0;
};

struct AxisPlanMetrics {
  double com_goal_gap_max = 0.0;       // max |xGT - dxGT| [m]
  double velocity_goal_gap_max = 0.0;  // max |vT - dvT| [m/s]
  GapByKind zmp_start_gap_max;         // max |xZ0 - dxZ0| [m]
  GapByKind zmp_end_gap_max;           // max |xZT - dxZT| [m]
  double zmp_seam_jump_max = 0.0;      // max |zmp_{k+1}(0) - zmp_k(T_k)| [m]
};

struct PlanMetrics {
  std::array<AxisPlanMetrics, 2> axes;  // x, y
  double duration = 0.0;                // [s]
  double zmp_margin_min = 0.0;          // least signed margin of the planned ZMP [m]
  double zmp_margin_min_time = 0.0;     // when it occurs [s]
  double time_outside_support = 0.0;    // total sampled time with the ZMP outside [s]
  std::vector<int> lift_off_fallbacks;  // intervals whose ZMP never entered the support sole
  std::vector<int> unsolved_intervals;  // intervals whose solver did not report Solved
  int solver_iterations = 0;            // summed over all intervals
};

// `samples` must come from sample_plans over `plans` (their spacing weighs time outside).
PlanMetrics compute_plan_metrics(std::span<const IntervalPlan> plans,
                                 std::span<const TimedSample> samples);

}  // namespace pedilab

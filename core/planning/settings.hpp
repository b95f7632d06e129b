#pragma once
// Settings of configured planners and interval solvers (values; a configured object keeps a copy).

#include "core/geometry/support_region.hpp"

namespace pedilab {

struct SolverSettings {
  double tolerance = 1e-12;  // convergence tolerance of iterative solvers
  int max_iterations = 200;
};

struct PlannerSettings {
  double gravity = 9.80665;      // [m/s^2]
  double ground_height = 0.0;    // level ground zZ [m]
  SoleGeometry sole;             // support regions and lift-off: the robot's (planner_settings_for)
  // When the ZMP never enters the support sole before T, the kicking foot lifts at this share of
  // T (and the diagnostics say so): late enough to keep weight on it, early enough to swing.
  double fallback_lift_off_share = 0.5;
  // The farthest the COM may be, horizontally, from the support region at any time of a plan [m]:
  // beyond it the support leg cannot reach under the body, so the plan diverged and is reported
  // unsolved (core/planning/com_reach.hpp). The robot's leg reach (planner_settings_for(RobotModel));
  // 0: the COM's height above the ground, where no robot model is loaded.
  double leg_reach = 0.0;
  // [m] The narrowest lateral distance of the sole centres the robot walks on (robot.yaml
  // `narrowest_stance`); 0: the sole's width. Read it through min_stance_width().
  double narrowest_stance = 0.0;
  SolverSettings solver;         // for planners built on an interval solver
};

// The narrowest lateral distance of the sole centres a planner or stepping layer may choose [m]:
// the robot's narrowest stance (0: none stated), at least the sole's width (soles side by side).
double min_stance_width(double narrowest_stance, const SoleGeometry& sole);
inline double min_stance_width(const PlannerSettings& s) { return min_stance_width(s.narrowest_stance, s.sole); }

// Throws std::invalid_argument naming the first bad setting (e.g. a sole left unset).
void check_planner_settings(const PlannerSettings& settings);

}  // namespace pedilab

#pragma once
// What the user asked of the robot, measured on the drive, the same for every planner: the task
// error (docs/metrics.md "Metrics"). Always against the commanded motion, never a plan's: a
// stepping layer that moved a foot pays for it here (its own record, footsteps.csv, says why), and a
// planner that does not pursue the paper's per-interval COM goals is not judged by them.
//   Touchdown error: each landed step's sole centre, kImpactWindow after its measured touchdown
//     (landing_metrics.hpp; the impact over, the sole loaded), against the commanded foot
//     placement of its interval, horizontal distance; its largest and mean over the landed steps.
//   Rest error: where the robot came to rest against the commanded stop: the measured DCM at the
//     end of the hold from the midpoint of the commanded final footholds (each foot's last
//     commanded target, its start if it never steps). Only when the whole motion was driven.
//   Time to rest: from the motion's end (the first holding sample) until the COM's horizontal speed
//     stays below kRestSpeed to the end of the hold; none if it never does.

#include <cmath>

#include "core/driver/drive_result.hpp"
#include "core/driver/landing_metrics.hpp"
#include "core/robot/robot_model.hpp"

namespace pedilab {

inline constexpr double kRestSpeed = 0.02;  // [m/s] the COM's horizontal speed at rest

struct TaskMetrics {
  int touchdowns = 0;                // landed steps measured
  double touchdown_error_max = NAN;  // [m]; NaN without a landed step
  double touchdown_error_mean = NAN;
  double rest_error = NAN;           // [m]; NaN unless the motion was driven to its end and held
  double time_to_rest = NAN;         // [s]; NaN if not at rest by the end of the hold
};

TaskMetrics measure_task(const RobotModel& model, const DriveResult& result, const LandingMetrics& landings);

}  // namespace pedilab

#pragma once
// Landings of a drive, from the contact state the drive's ContactDetector took from the foot
// sensors each control step (DriveSample::contact): per touchdown of a foot that was swinging in
// the plan, its timing against the plan's seam and its impact; and bounces.
//
// Touchdown of interval k (a step by foot f, planned to land at the interval's end, the seam):
// f's first lift-off the detector confirms within the interval is its measured lift-off; its first
// touchdown after that (in this interval or later) dated at or after the swing's midpoint (half-way
// from the measured lift-off to the seam) its measured touchdown; each at its threshold crossing
// (DriveSample::contact_since: the end of the control step whose mean force crossed, so within the
// 1 ms before). A touchdown before the midpoint is the sole falling back onto the floor just after
// it left (the plan has only begun to raise it), not a landing: counted as a lift-off retouch
// (measured on walk-long with dcm-tracking: 12 ms after the lift-off, 8 of 14 steps). Timing
// error = measured - planned (negative: early). A foot that never leaves contact in its interval,
// or never lands before the run ends, has no touchdown (counted as missed).
// Impact: the largest vertical force within kImpactWindow after the touchdown: on f, the true
// contact force (what the metrics use) and the sensed one; and the floor's total (both feet, true),
// the whole robot's deceleration; as multiples of the robot's weight in the summary.
// Bounce: a run of control steps of the motion in which neither foot's sensed vertical force
// reaches the contact detector's off-threshold (a walk has no flight phase); from the forces, not
// the contact state, whose lift-off dwell would hide it.

#include <vector>

#include "core/driver/drive_result.hpp"
#include "core/planning/state.hpp"

namespace pedilab {

inline constexpr double kImpactWindow = 0.05;  // [s] after a touchdown

struct Touchdown {
  int interval = 0;
  StepFoot foot = StepFoot::Left;
  double planned_time = 0.0;     // the seam [s]
  double lift_off_time = NAN;    // measured [s]; NaN if the foot never left contact
  double measured_time = NAN;    // NaN if it did not land (missed)
  double peak_force = NAN;       // true contact fz [N]
  double peak_sensed_force = NAN;  // sensed fz [N]
  double peak_total_force = NAN;   // both feet's true fz [N]

  bool landed() const { return measured_time == measured_time; }
  double timing_error() const { return measured_time - planned_time; }  // [s]
};

struct LandingMetrics {
  std::vector<Touchdown> touchdowns;  // one per stepping interval reached, in order
  int landed = 0;
  int missed = 0;
  double timing_error_mean = 0.0;     // [s] over the landed ones, signed
  double timing_error_max = 0.0;      // [s] the largest in magnitude, with its sign
  double peak_force_max = 0.0;        // multiples of the weight m g, true contact force
  double peak_force_mean = 0.0;
  double peak_sensed_force_max = 0.0;  // sensed
  double peak_total_force_max = 0.0;   // both feet, true
  double peak_total_force_mean = 0.0;
  int lift_off_retouches = 0;         // touchdowns before the swing's midpoint (not landings)
  int bounces = 0;
  double bounce_time = 0.0;           // total [s]
  double bounce_max = 0.0;            // the longest [s]
};

// `weight` = m g [N].
LandingMetrics measure_landings(const DriveResult& result, double weight);

}  // namespace pedilab

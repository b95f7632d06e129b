#pragma once
// How well a drive's sensing saw the robot, over the motion (t in (0, end], as the drive metrics):
// the ZMP from the foot sensors against the true centre of pressure of the floor contacts, and the
// estimator's COM, DCM and trunk attitude against the simulation's truth (all zero with the
// simulator estimator, which is the truth).
//
// The true DCM is c + c' / omega with omega = sqrt(g / (c_z - ground)) from the true COM. The lag
// of the estimated DCM is the shift of the estimate in time (whole control periods, 0 to 50 ms)
// that minimises its RMS difference from the truth.

#include "core/driver/drive_result.hpp"

namespace pedilab {

struct SensingMetrics {
  // Sensed minus true ZMP, Euclidean [m], over the samples where both are defined.
  double zmp_difference_rms = 0.0;
  double zmp_difference_max = 0.0;
  double zmp_sensed_undefined_time = 0.0;  // motion time without a sensed ZMP [s]
  // Estimated minus true [m], [rad].
  double com_error_rms = 0.0;       // 3-D
  double com_error_max = 0.0;
  double dcm_error_rms = 0.0;       // horizontal
  double dcm_error_max = 0.0;
  double dcm_lag = 0.0;             // [s]
  double attitude_error_rms = 0.0;  // the rotation between the estimated and the true trunk orientation
  double attitude_error_max = 0.0;
  double tilt_error_max = 0.0;      // its roll/pitch part: the angle between the two trunk z axes
};

// `gravity` [m/s^2].
SensingMetrics measure_sensing(const DriveResult& result, double gravity);

}  // namespace pedilab

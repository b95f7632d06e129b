#pragma once
// The figures of a drive, whichever planner made the motion: measured against planned ZMP and COM,
// the measured ZMP's margin to the planned support region, foot slip, peak joint torques against
// each joint's own limit; the landings and the sensing; the balance against the loaded soles.
// Over the motion (t in (0, end]); the hold after it only counts for the fall (and a late last
// landing).

#include <string>
#include <vector>

#include "core/metrics/margin_figures.hpp"
#include "core/driver/balance_metrics.hpp"
#include "core/driver/task_metrics.hpp"
#include "core/driver/drive_result.hpp"
#include "core/driver/landing_metrics.hpp"
#include "core/driver/sensing_metrics.hpp"
#include "core/robot/robot_model.hpp"
#include "core/robot/torque_peak.hpp"

namespace pedilab {

using DriveTorquePeak = TorquePeak;  // of the applied torques

struct DriveMetrics {
  double duration = 0.0;           // motion time recorded [s]
  std::size_t samples = 0;         // motion samples
  // Measured ZMP (centre of pressure of the floor contacts) minus planned ZMP, Euclidean [m],
  // over the samples where the floor carries the robot.
  double zmp_error_max = 0.0;
  double zmp_error_max_time = 0.0;
  double zmp_error_rms = 0.0;
  double zmp_undefined_time = 0.0;  // motion time with the floor carrying less than the threshold [s]
  // Signed distance of the measured ZMP to the planned support region (positive inside) [m].
  // Control step (t_{k-1}, t_k] is measured against the planned region at its end (exact at the
  // seams, which fall on control steps; a lift-off inside a step counts from its start) with the
  // margin linear between the measured ZMPs at its ends (core/metrics/margin_profile.hpp; the
  // first step holds its end's margin); a step with no ZMP at an end counts as outside.
  // Its least over the samples with a ZMP.
  MarginFigures zmp_margin;
  // Measured COM minus planned COM, Euclidean in 3-D [m].
  double com_error_max = 0.0;
  double com_error_max_time = 0.0;
  double com_error_rms = 0.0;
  // Horizontal drift of a sole centre while that sole carries at least the contact threshold,
  // from where it was when the load began [m].
  double foot_slip_max = 0.0;
  double foot_slip_max_time = 0.0;
  std::vector<DriveTorquePeak> torque_peaks;  // every joint, model order, against its own limit
  double torque_ratio_max = 0.0;              // max over joints of |tau| / the joint's limit
  std::string torque_ratio_max_joint;
  double torque_ratio_max_limit = 0.0;        // that joint's limit [N m]
  std::string torque_ratio_max_limit_source;  // TorqueLimit::source
  double self_contact_time = 0.0;             // time with two links of the robot touching [s]
  // The trunk's heading (its x axis about the world z) measured against the plan's (the feet's
  // heading, Feet::heading), wrapped to (-pi, pi] [rad]: at the last motion sample and the largest.
  double trunk_yaw_end = 0.0;
  double planned_heading_end = 0.0;
  double heading_error_end = 0.0;
  double heading_error_max = 0.0;
  LandingMetrics landings;                    // touchdowns against the plan, impacts, bounces
  SensingMetrics sensing;                     // sensed ZMP and the estimator against the truth
  BalanceMetrics balance;                     // CoP and DCM against the soles actually loaded
  TaskMetrics task;                           // touchdowns and rest against the commanded motion
};

// `contact_threshold`: the driver's (RobotDriver::contact_threshold()).
DriveMetrics measure_drive(const RobotModel& model, const DriveResult& result, double contact_threshold);

}  // namespace pedilab

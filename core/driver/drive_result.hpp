#pragma once
// What a drive records: per control step the planned target and the measurements, per interval
// the planned and measured boundary states, and how the run ended.

#include <array>
#include <optional>
#include <span>
#include <string>
#include <vector>

#include <Eigen/Core>
#include <Eigen/Geometry>

#include "core/driver/drive_settings.hpp"
#include "core/driver/fall_detector.hpp"
#include "core/planning/interval_plan.hpp"
#include "core/stepping/stepping_layer.hpp"
#include "core/whole_body/whole_body_target.hpp"

namespace pedilab {

// A closed-loop drive's stabiliser signals at one control step (zero for an open-loop drive).
struct StabiliserSample {
  Eigen::Vector2d desired_zmp = Eigen::Vector2d::Zero();  // after the clamp [m]
  Eigen::Vector2d dcm_error = Eigen::Vector2d::Zero();    // estimated - reference [m]
  Eigen::Vector2d com_offset = Eigen::Vector2d::Zero();   // COM target - planned [m]
  std::array<Eigen::Vector2d, 2> foot_tilt{Eigen::Vector2d::Zero(), Eigen::Vector2d::Zero()};  // roll, pitch [rad]
  double foot_height_difference = 0.0;                    // [m]
  bool zmp_saturated = false;
};

// One control step, recorded at its end (time t from the motion's start).
struct DriveSample {
  WholeBodyTarget planned;  // the plan at t (planned.t == t)
  int interval = 0;         // the interval being executed; the last one while holding
  bool holding = false;     // after the motion: holding the last posture
  ComState com;             // measured (the simulation's truth)
  ComState estimated_com;   // the drive's estimator's (DriveResult::estimator)
  Eigen::Vector3d base_position = Eigen::Vector3d::Zero();
  Eigen::Quaterniond base_orientation = Eigen::Quaterniond::Identity();
  Eigen::Vector2d zmp = Eigen::Vector2d::Zero();  // measured; meaningful when zmp_defined
  bool zmp_defined = false;
  double left_force = 0.0;  // floor's vertical force on each sole [N]
  double right_force = 0.0;
  // From the ankle force/torque sensors (as sensed: any sensor perturbation included).
  Eigen::Vector2d zmp_sensed = Eigen::Vector2d::Zero();  // meaningful when zmp_sensed_defined
  bool zmp_sensed_defined = false;
  double left_sensed_force = 0.0;   // sensed fz [N]
  double right_sensed_force = 0.0;
  std::array<bool, 2> contact{};    // [left, right]: the drive's ContactDetector
  std::array<double, 2> contact_since{};  // when each foot's state began (its threshold crossing) [s]
  // The estimator's trunk orientation and DCM (ComEstimate).
  Eigen::Quaterniond estimated_orientation = Eigen::Quaterniond::Identity();
  Eigen::Vector2d estimated_dcm = Eigen::Vector2d::Zero();
  Eigen::Vector3d left_sole = Eigen::Vector3d::Zero();  // measured sole centres
  Eigen::Vector3d right_sole = Eigen::Vector3d::Zero();
  double left_sole_yaw = 0.0;  // measured headings [rad]
  double right_sole_yaw = 0.0;
  Eigen::Vector2d push = Eigen::Vector2d::Zero();       // external force applied [N]
  bool self_contact = false;
  StabiliserSample stabiliser;
};

struct IntervalRecord {
  int index = 0;
  double start_time = 0.0;  // [s] from the motion's start
  double T = 0.0;           // as executed: a whole number of control periods
  // As planned (whole control periods): longer than T where the step ended at an early touchdown
  // (a stepping layer that retargets in the swing; drive.hpp).
  double planned_T = 0.0;
  StepFoot foot = StepFoot::Stay;
  ComState planned_start;   // the state the interval was planned from
  ComState measured_start;  // the simulation's truth
  // The estimator's at the start, online with the COM noise added: what the planner was given.
  ComState estimated_start;
  ComState planned_end;
  ComState measured_end;    // at the interval's end (its last recorded sample)
  bool finished = false;    // false if the run ended inside it
  double zmp_error_max = 0.0;  // over its samples with a measured ZMP [m]
  double com_error_max = 0.0;  // [m]
  double plan_seconds = 0.0;   // wall time of its plan() call (online mode; 0 in playback)
  // Plan-ahead mode: planned from the prediction (planned_start) in the second thread, and
  // whether the loop had to wait for it at the boundary (a deadline miss).
  bool planned_ahead = false;
  bool plan_ahead_late = false;
  // The foot placement: as commanded, and as planned at the boundary (after the stepping layer,
  // the same unless it moved it or the planner chooses its landings); the layer's signals at this
  // boundary (zero where it did not run).
  Eigen::Vector3d commanded_target = Eigen::Vector3d::Zero();
  Eigen::Vector3d realised_target = Eigen::Vector3d::Zero();
  bool stepping_moved = false;
  SteppingSignals stepping;
  // A layer that retargets in the swing: how many ticks moved the step in flight; the realised
  // target is then the landing the swing went to (where it was at an early touchdown), `stepping`
  // the last tick's signals.
  int swing_retargets = 0;
};

enum class DriveEnd { Completed, Fell, IkFailed, PlanFailed };
const char* to_string(DriveEnd end);  // "completed", "fell", "ik_failed", "plan_failed"

struct DriveTiming {  // wall time [s]
  double plan = 0.0;
  double ik = 0.0;
  double simulation = 0.0;
  double total = 0.0;
};

struct DriveResult {
  DriveEnd end = DriveEnd::Completed;
  double end_time = 0.0;       // time of the last recorded sample [s]
  std::optional<Fall> fall;    // when end == Fell (time from the motion's start)
  std::string failure;         // the IK's or the planner's message for IkFailed / PlanFailed
  double control_period = 0.0;
  double ground_height = 0.0;  // the driver's floor height [m]
  ComEstimatorKind estimator = ComEstimatorKind::Simulator;  // what fed online replanning
  ContactDetectorSettings contact;  // the contact detector's, as run
  std::vector<DriveSample> samples;
  Eigen::MatrixXd torques;     // joints x samples.size() (columns beyond are unused capacity)
  Eigen::MatrixXd joint_positions;  // measured, the same layout [rad] (with the base pose: the posture)
  std::vector<IntervalRecord> intervals;
  // What was executed: the caller's plans (playback) or the Drive's replanned ones (online); valid
  // while those live and until the next run.
  std::span<const IntervalPlan> plans;
  DriveTiming timing;
  // The controller's time in each control period of the motion (not the settling or the hold),
  // in order [s]: the estimate, at a boundary the plan (unless planned ahead) and the first
  // postures' IK, the warm-started IK step and the joint references; never the robot's own step
  // (the simulator). Compare with control_period (tick_statistics()).
  std::vector<double> tick_seconds;
  int plan_ahead_late = 0;     // boundaries whose plan-ahead result was not ready
  bool closed_loop = false;    // a feedback stabiliser ran between the plan and the IK
  // The robot's trunk yield (core/whole_body/whole_body_ik.hpp): the largest deviation of the
  // trunk's orientation target the IK took [rad], and in how many solves.
  double ik_trunk_yield_max = 0.0;
  long ik_trunk_yielded_solves = 0;
  // Closed loop: the corrected targets the IK reached only to within ten times its tolerances and
  // that were commanded all the same (StabilisedReferences::near_misses); 0 open loop.
  int ik_near_misses = 0;
  bool stepping_active = false;  // a stepping layer other than `none` ran at the boundaries (online)
  // Replans inside the intervals (DriveSettings::replan_every): how many were made, how many the
  // planner refused (the interval's plan then kept, the first reason in replan_refusal), and the
  // largest jump of the reference ZMP at a replan's tick [m] (0 where the start is held exactly).
  int replans = 0;
  int replans_refused = 0;
  std::string replan_refusal;
  double replan_zmp_jump_max = 0.0;

  bool fell() const { return end == DriveEnd::Fell; }
  // The whole motion driven and the robot standing: neither a fall nor a stop (IK failure,
  // unsolved plan). Robustness trials and the drive stages count the rest as "falls or stops".
  bool finished_standing() const { return end == DriveEnd::Completed; }
};

}  // namespace pedilab

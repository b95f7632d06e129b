#pragma once
// The COM state and the sole centres from what a real robot measures: its joint encoders and its
// trunk's IMU, nothing of the simulation's truth.
//
// Orientation: the IMU's gyro and accelerometer through AttitudeEstimator (a complementary filter,
// attitude_estimator.hpp), started from the posture the robot is set down in (the drive's first
// IK posture, which the controller commanded); the accelerometer's lever arm is the IMU's position
// from the stance sole centre (the robot rocks about its support).
//
// Position: forward kinematics of the nominal model (the robot's own, not a perturbed copy) with
// the trunk oriented as estimated gives the COM relative to each sole; the stance sole stands
// flat on the floor where it landed, so the COM is that sole's position plus the kinematic offset.
// The first stance sole stands where the motion starts it (the plan's initial foot position); when
// the support passes to the other foot, that foot's position is taken from the kinematics at that
// moment, at the floor height of the previous stance sole (leg odometry: both feet are down then).
//
// Velocity: the finite difference of the kinematic COM offset from the stance sole over one
// control period (both ends of a difference use the same sole, so a support change does not jump
// it), through a first-order low-pass of cutoff fc: v += a (v_fd - v), a = 1 - exp(-2 pi fc dt).
// Unfiltered, the difference passes the stance sole's ringing in its soft contact, the landings'
// impacts and, on a real robot, the encoders' quantisation amplified by 1/dt; the low-pass lags by
// about 1/(2 pi fc). The default 20 Hz lags by 8 ms, 5 % of UT-mu2's LIPM time constant
// sqrt(z/g) = 0.17 s, and was the best of 5 to 1e5 Hz on the forward walk with the simulator's
// true trunk orientation: horizontal velocity error against the simulator's 5.2 mm/s RMS, against
// 8.4 at 10 Hz, 6.5 at 50 Hz and 10.8 unfiltered. With the IMU's attitude it is 7.0 mm/s RMS (the
// attitude's own ripple, differentiated), the position error 4.7 mm max (4.5 with the truth).
//
// DCM: xi = c + c' / omega (horizontal), omega = sqrt(g / (c_z - z_stance)) with z_stance the
// stance sole's height; it carries the velocity's low-pass lag (8 ms at 20 Hz).
//
// One per drive and thread; update() allocates nothing.

#include <array>
#include <memory>
#include <optional>

#include <Eigen/Core>
#include <Eigen/Geometry>

#include "core/driver/attitude_estimator.hpp"
#include "core/driver/robot_driver.hpp"
#include "core/robot/robot_data.hpp"

namespace pedilab {

struct ComEstimate {
  ComState com;
  Feet soles;  // sole centres, world frame [m]
  Eigen::Vector2d dcm = Eigen::Vector2d::Zero();  // com.xy + com_velocity.xy / omega [m]
  Eigen::Quaterniond trunk_orientation = Eigen::Quaterniond::Identity();  // estimated (IMU filter) or true
  std::array<bool, 2> contact{};  // [left, right] from the foot sensors (ContactDetector), hysteresis
  double omega = 0.0;             // sqrt(g / (com.z - ground)) used for dcm [1/s]
};

// The DCM of `e` with omega from its COM height above `ground` (omega 0 and the DCM at the COM if
// the COM is not above it).
void set_dcm(ComEstimate& e, double gravity, double ground);

class KinematicComEstimator {
 public:
  KinematicComEstimator(std::shared_ptr<const RobotModel> model, double control_period);

  // From rest, with `stance` standing at `sole` (its sole centre, world frame), the velocity's
  // low-pass at `velocity_cutoff` [Hz], the trunk's orientation from `orientation` (the posture it
  // was set down in; none: m.base_orientation). Throws std::invalid_argument for a cutoff that is
  // not a positive number or bad attitude settings.
  void start(const RobotMeasurement& m, StepFoot stance, const Eigen::Vector3d& sole, double velocity_cutoff,
             const AttitudeFilterSettings& attitude = {},
             const std::optional<Eigen::Quaterniond>& orientation = std::nullopt);
  // The support passes to `stance` (nothing if it supports already), placed by the kinematics of
  // the last update.
  void set_stance(StepFoot stance);
  // Standing still (settling) or walking: the attitude filter's gain (attitude_estimator.hpp).
  void set_standing(bool standing) { attitude_.set_standing(standing); }
  // The estimate from this control period's measurement (its encoders and IMU only).
  void update(const RobotMeasurement& m);

  const ComEstimate& estimate() const { return estimate_; }
  StepFoot stance() const { return stance_; }

 private:
  void solve_kinematics(const RobotMeasurement& m);  // com_ and soles_ relative to the trunk origin, attitude_'s axes
  void publish();                                    // estimate_ from the stance sole and the kinematics
  Eigen::Vector3d com_from(StepFoot foot) const { return com_ - soles_.of(foot); }

  RobotData data_;
  AttitudeEstimator attitude_;
  double dt_;
  double alpha_ = 1.0;            // the low-pass's gain per control period
  StepFoot stance_ = StepFoot::Left;
  Eigen::Vector3d stance_sole_ = Eigen::Vector3d::Zero();  // world [m]
  Eigen::Vector3d com_ = Eigen::Vector3d::Zero();          // kinematics, trunk origin at 0, world axes
  Feet soles_;                                             // likewise
  Eigen::Vector3d trunk_ = Eigen::Vector3d::Zero();        // the trunk body's origin (the IMU), likewise
  Eigen::Vector3d velocity_ = Eigen::Vector3d::Zero();
  ComEstimate estimate_;
};

}  // namespace pedilab

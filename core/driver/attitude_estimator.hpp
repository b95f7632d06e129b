#pragma once
// The trunk's orientation from its IMU: a complementary filter on the rotation group (Mahony,
// Hamel, Pflimlin, "Nonlinear complementary filters on the special orthogonal group", IEEE TAC
// 2008, its "explicit complementary filter" with gyro bias estimation). The gyro is integrated;
// the accelerometer's direction, taken as the up direction, pulls the estimate's tilt towards it
// with the error e = a_hat x v_hat (v_hat the estimate's up direction in the trunk frame):
//   omega_used = gyro - b + kp w e,   b' = -ki w e,   q' = q (0, omega_used) / 2,
// kp = 2 pi fc (fc the crossover: the tilt follows the gyro above fc, the accelerometer below),
// ki = kp^2 / 4 (the bias loop critically damped). w in [0, 1] trusts the accelerometer less as
// its magnitude leaves g (an impact, a push): 1 at |a| = g, 0 beyond |a| = g (1 +- gate).
// Walking, the trunk's own acceleration makes the accelerometer a poor reference (on UT-mu2 it
// tilts the accelerometer's "up" by degrees: at fc = 0.5 Hz the tilt error reaches 3.8 deg on the
// forward walk): the default fc = 0.02 Hz leaves the tilt to the gyro over a walk and corrects only
// its drift. Standing still it is a good reference (set_standing: 3 Hz, which also takes the
// gyro's bias about the vertical, the one the accelerometer cannot see, within the drive's 0.5 s
// of settling).
// The accelerometer at the trunk reads its point's acceleration besides gravity; a robot that rocks
// on its soles (a floor that is not level under feet set down level: UT-mu2 on a 1.6 deg slope
// rocks at 3.6 Hz by +-1.5 deg for the whole settling, 2.5 m/s^2 at the trunk, 14 deg of false
// "up", and the standing filter ended up to 10 deg off) rotates as one body about its support, so
// while standing update() takes the IMU's lever arm r from the support and removes that
// rotation's part:
//   a_gravity = a - (alpha x r + w x (w x r)),  w = gyro - b, alpha w's difference over a period
// (unfiltered: a low-pass's lag leaves the rocking in, 2.7 deg at 20 Hz in a rigid rocking model,
// 0.2 deg without; the gyro's 0.002 rad/s noise per sample then moves the standing tilt by 0.1 deg
// rms at rest). Walking, the legs move (the body is not rigid) and the low fc leaves the
// accelerometer little say: no compensation.
// Yaw is the gyro's alone while walking.
// Lag: none for the rotation the gyro sees (its readings are the control period's mean, so the
// estimate lags the truth by half a period, 0.5 ms); the accelerometer's non-gravity part enters
// low-passed at fc.
// Measured (bcr, playback, UT-mu2; sensing metrics): attitude error max 0.20 deg on walk-forward,
// 0.24 deg on the 10 s walk-long; with gyro noise 0.002 rad/s and accelerometer noise 0.02 m/s^2
// (sd per sample) 0.45 deg on walk-forward (0.18 before the lever arm: its difference of the gyro
// carries the noise into the standing filter, 0.3 deg at the settling's end). On a floor tilted
// 1.6 deg: 0.37 (roll) and 0.78 deg (pitch) after the settling, 5.9 and 2.9 before the lever arm.
// A gyro bias about the tilt axes is what it handles worst: 0.0087 rad/s (0.5 deg/s) on every axis
// (and 0.05 m/s^2 on the accelerometer's) gives 1.9 deg on walk-forward (4.1 deg on walk-long
// before the lever arm; standing_tilt_bias: 0.55 deg on walk-forward, but the settling sway of a
// robot with model errors then corrupts the calibration).
//
// No allocation.

#include <Eigen/Core>
#include <Eigen/Geometry>

#include "core/driver/robot_driver.hpp"

namespace pedilab {

struct AttitudeFilterSettings {
  double cutoff = 0.02;          // fc [Hz] while walking, > 0
  double standing_cutoff = 3.0;  // fc [Hz] while standing still (set_standing), > 0
  bool estimate_gyro_bias = true;
  // Also the tilt axes' bias while standing (the ki loop at standing_cutoff). Off by default: a
  // robot settling into its contacts sways, and the loop takes the sway's accelerations for a bias
  // (0.005 rad/s wrong on a trial with link-mass, trunk-COM and gain errors, whose tilt then ran
  // off by 1.3 deg in 2.4 s); walking, the loop at `cutoff` still pulls a tilt bias in, slowly.
  bool standing_tilt_bias = false;
  double gate = 0.5;             // share of g, > 0
};

// Throws std::invalid_argument naming the setting.
void check_attitude_filter_settings(const AttitudeFilterSettings& settings);

class AttitudeEstimator {
 public:
  // From `orientation` (trunk to world), no bias; `dt` the IMU's period [s], `gravity` [m/s^2].
  void start(const Eigen::Quaterniond& orientation, double dt, double gravity, const AttitudeFilterSettings& settings);
  // Standing still (the drive's settling) the accelerometer reads gravity alone and the gyro its
  // bias: the filter then runs at standing_cutoff, pulling in the tilt (and the tilt axes' bias if
  // standing_tilt_bias) within the settling time, and the bias about the vertical is the gyro's
  // mean along it; walking starts from those.
  void set_standing(bool standing);
  // One IMU sample; `lever_arm`: the IMU's position from the point the robot rotates about (its
  // support sole), trunk frame [m], used while standing (zero: no compensation).
  void update(const ImuMeasurement& imu, const Eigen::Vector3d& lever_arm = Eigen::Vector3d::Zero());

  const Eigen::Quaterniond& orientation() const { return orientation_; }
  const Eigen::Vector3d& gyro_bias() const { return bias_; }

 private:
  Eigen::Quaterniond orientation_ = Eigen::Quaterniond::Identity();
  Eigen::Vector3d bias_ = Eigen::Vector3d::Zero();
  Eigen::Vector3d last_rate_ = Eigen::Vector3d::Zero();  // gyro - bias of the last sample [rad/s]
  bool has_last_rate_ = false;
  AttitudeFilterSettings settings_;
  double dt_ = 0.0, gravity_ = 0.0, kp_ = 0.0, ki_ = 0.0;
  bool standing_ = false;
  Eigen::Vector3d standing_gyro_sum_ = Eigen::Vector3d::Zero();
  int standing_samples_ = 0;
};

}  // namespace pedilab

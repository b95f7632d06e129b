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
// Yaw is the gyro's alone while walking.
// Lag: none for the rotation the gyro sees (its readings are the control period's mean, so the
// estimate lags the truth by half a period, 0.5 ms); the accelerometer's non-gravity part enters
// low-passed at fc.
// Measured (bcr, playback, UT-mu2; sensing metrics): attitude error max 0.18 deg on walk-forward,
// 0.24 deg on the 10 s walk-long; with gyro noise 0.002 rad/s and accelerometer noise 0.02 m/s^2
// (sd per sample) 0.18 deg on walk-forward. A gyro bias about the tilt axes is what it handles
// worst: 0.0087 rad/s (0.5 deg/s) on every axis (and 0.05 m/s^2 on the accelerometer's) gives
// 1.6 deg on walk-forward, 4.1 deg on walk-long (standing_tilt_bias: 0.55 deg on walk-forward, but
// the settling sway of a robot with model errors then corrupts the calibration).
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
  void update(const ImuMeasurement& imu);

  const Eigen::Quaterniond& orientation() const { return orientation_; }
  const Eigen::Vector3d& gyro_bias() const { return bias_; }

 private:
  Eigen::Quaterniond orientation_ = Eigen::Quaterniond::Identity();
  Eigen::Vector3d bias_ = Eigen::Vector3d::Zero();
  AttitudeFilterSettings settings_;
  double dt_ = 0.0, gravity_ = 0.0, kp_ = 0.0, ki_ = 0.0;
  bool standing_ = false;
  Eigen::Vector3d standing_gyro_sum_ = Eigen::Vector3d::Zero();
  int standing_samples_ = 0;
};

}  // namespace pedilab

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
// Yaw is the gyro's alone (the accelerometer cannot see it): its error grows with the gyro's bias.
// Lag: none for the tilt the gyro sees; the accelerometer's non-gravity part (the trunk's own
// acceleration, ~1 m/s^2 walking UT-mu2) enters low-passed at fc.
//
// No allocation.

#include <Eigen/Core>
#include <Eigen/Geometry>

#include "core/driver/robot_driver.hpp"

namespace pedilab {

struct AttitudeFilterSettings {
  double cutoff = 0.5;         // fc [Hz], > 0
  bool estimate_gyro_bias = true;
  double gate = 0.5;           // share of g, > 0
};

// Throws std::invalid_argument naming the setting.
void check_attitude_filter_settings(const AttitudeFilterSettings& settings);

class AttitudeEstimator {
 public:
  // From `orientation` (trunk to world), no bias; `dt` the IMU's period [s], `gravity` [m/s^2].
  void start(const Eigen::Quaterniond& orientation, double dt, double gravity, const AttitudeFilterSettings& settings);
  void update(const ImuMeasurement& imu);

  const Eigen::Quaterniond& orientation() const { return orientation_; }
  const Eigen::Vector3d& gyro_bias() const { return bias_; }

 private:
  Eigen::Quaterniond orientation_ = Eigen::Quaterniond::Identity();
  Eigen::Vector3d bias_ = Eigen::Vector3d::Zero();
  double dt_ = 0.0, gravity_ = 0.0, kp_ = 0.0, ki_ = 0.0, gate_ = 0.0;
};

}  // namespace pedilab

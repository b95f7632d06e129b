// AttitudeEstimator: Mahony's explicit complementary filter, one IMU sample per update.
#include "core/driver/attitude_estimator.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <stdexcept>

#include <fmt/format.h>

namespace pedilab {

void check_attitude_filter_settings(const AttitudeFilterSettings& s) {
  if (!(s.cutoff > 0.0) || !std::isfinite(s.cutoff)) {
    throw std::invalid_argument(fmt::format("estimator.attitude_cutoff: must be a positive number [Hz], got {}", s.cutoff));
  }
  if (!(s.standing_cutoff > 0.0) || !std::isfinite(s.standing_cutoff)) {
    throw std::invalid_argument(
        fmt::format("estimator.attitude_standing_cutoff: must be a positive number [Hz], got {}", s.standing_cutoff));
  }
  if (!(s.gate > 0.0) || !std::isfinite(s.gate)) {
    throw std::invalid_argument(fmt::format("estimator.attitude_gate: must be a positive number, got {}", s.gate));
  }
}

void AttitudeEstimator::start(const Eigen::Quaterniond& orientation, double dt, double gravity,
                              const AttitudeFilterSettings& settings) {
  check_attitude_filter_settings(settings);
  if (!(dt > 0.0) || !(gravity > 0.0)) {
    throw std::invalid_argument(fmt::format("attitude estimator: period {} s, gravity {} m/s^2", dt, gravity));
  }
  orientation_ = orientation.normalized();
  bias_.setZero();
  last_rate_.setZero();
  has_last_rate_ = false;
  dt_ = dt;
  gravity_ = gravity;
  settings_ = settings;
  set_standing(false);
}

void AttitudeEstimator::set_standing(bool standing) {
  standing_ = standing;
  standing_gyro_sum_.setZero();
  standing_samples_ = 0;
  kp_ = 2.0 * std::numbers::pi * (standing ? settings_.standing_cutoff : settings_.cutoff);
  const bool tilt_bias = settings_.estimate_gyro_bias && (!standing || settings_.standing_tilt_bias);
  ki_ = tilt_bias ? 0.25 * kp_ * kp_ : 0.0;
}

void AttitudeEstimator::update(const ImuMeasurement& imu, const Eigen::Vector3d& lever_arm) {
  // The rotation about the support, as the gyro sees it, taken out of the accelerometer's reading.
  const Eigen::Vector3d rate_seen = imu.gyro - bias_;
  const Eigen::Vector3d angular_acceleration =
      has_last_rate_ ? Eigen::Vector3d((rate_seen - last_rate_) / dt_) : Eigen::Vector3d::Zero();
  last_rate_ = rate_seen;
  has_last_rate_ = true;
  // Standing, the robot rocks on its soles as one body; walking, its legs move and the low fc
  // leaves the accelerometer little say.
  const Eigen::Vector3d arm = standing_ ? lever_arm : Eigen::Vector3d::Zero();
  const Eigen::Vector3d specific_force = imu.accelerometer - angular_acceleration.cross(arm) -
                                         rate_seen.cross(rate_seen.cross(arm));
  Eigen::Vector3d correction = Eigen::Vector3d::Zero();
  const double magnitude = specific_force.norm();
  const double trust = std::max(0.0, 1.0 - std::abs(magnitude - gravity_) / (settings_.gate * gravity_));
  if (trust > 0.0) {
    const Eigen::Vector3d up_estimated = orientation_.conjugate() * Eigen::Vector3d::UnitZ();
    const Eigen::Vector3d error = (specific_force / magnitude).cross(up_estimated);
    correction = trust * error;
  }
  bias_ -= ki_ * dt_ * correction;  // the correction is horizontal: the tilt axes' bias
  if (standing_ && settings_.estimate_gyro_bias) {
    // The vertical axis' bias, which the accelerometer cannot see: the gyro's mean along it.
    const Eigen::Vector3d up = orientation_.conjugate() * Eigen::Vector3d::UnitZ();
    standing_gyro_sum_ += imu.gyro;
    const Eigen::Vector3d mean = standing_gyro_sum_ / ++standing_samples_;
    bias_ += (mean - bias_).dot(up) * up;
  }
  const Eigen::Vector3d rate = imu.gyro - bias_ + kp_ * correction;
  // The exact rotation of a constant rate over the period.
  const double angle = rate.norm() * dt_;
  if (angle > 0.0) orientation_ = orientation_ * Eigen::Quaterniond(Eigen::AngleAxisd(angle, rate.normalized()));
  orientation_.normalize();
}

}  // namespace pedilab

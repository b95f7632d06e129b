// KinematicComEstimator: the IMU's attitude, forward kinematics from the stance sole, leg odometry
// at support changes, the low-passed finite-difference velocity, the DCM.
#include "core/driver/kinematic_com_estimator.hpp"

#include <cmath>
#include <numbers>
#include <stdexcept>

#include <fmt/format.h>

namespace pedilab {

KinematicComEstimator::KinematicComEstimator(std::shared_ptr<const RobotModel> model, double control_period)
    : data_(std::move(model)), dt_(control_period) {
  if (!(dt_ > 0.0)) throw std::invalid_argument(fmt::format("kinematic estimator: control period {} s", dt_));
}

void KinematicComEstimator::solve_kinematics(const RobotMeasurement& m) {
  const RobotModel& model = data_.model();
  auto q = data_.qpos();
  const int base = model.base_qpos();
  q.segment<3>(base).setZero();
  const Eigen::Quaterniond& imu = attitude_.orientation();
  q.segment<4>(base + 3) << imu.w(), imu.x(), imu.y(), imu.z();
  const auto joints = model.joints();
  for (std::size_t j = 0; j < joints.size(); ++j) q(joints[j].qpos) = m.joint_positions(static_cast<Eigen::Index>(j));
  data_.update_kinematics();
  com_ = data_.com();
  trunk_ = data_.body_position(model.trunk_body());
  soles_.left = data_.sole_centre(StepFoot::Left);
  soles_.right = data_.sole_centre(StepFoot::Right);
  if (!com_.allFinite() || !soles_.left.allFinite() || !soles_.right.allFinite()) {
    throw SimulationDiverged(fmt::format("t = {:.4f} s: the kinematic COM estimate is not finite", m.time));
  }
}

void KinematicComEstimator::publish() {
  estimate_.com.position = stance_sole_ + com_from(stance_);
  estimate_.com.velocity = velocity_;
  const StepFoot other = other_foot(stance_);
  estimate_.soles.of(stance_) = stance_sole_;
  estimate_.soles.of(other) = stance_sole_ + (soles_.of(other) - soles_.of(stance_));
  estimate_.trunk_orientation = attitude_.orientation();
  set_dcm(estimate_, data_.model().gravity(), stance_sole_.z());
}

void set_dcm(ComEstimate& e, double gravity, double ground) {
  const double height = e.com.position.z() - ground;
  e.omega = height > 0.0 ? std::sqrt(gravity / height) : 0.0;
  e.dcm = e.com.position.head<2>();
  if (e.omega > 0.0) e.dcm += e.com.velocity.head<2>() / e.omega;
}

void KinematicComEstimator::start(const RobotMeasurement& m, StepFoot stance, const Eigen::Vector3d& sole,
                                  double velocity_cutoff, const AttitudeFilterSettings& attitude,
                                  const std::optional<Eigen::Quaterniond>& orientation) {
  if (!(velocity_cutoff > 0.0) || !std::isfinite(velocity_cutoff)) {
    throw std::invalid_argument(fmt::format("estimator.velocity_cutoff: must be a positive number [Hz], got {}",
                                            velocity_cutoff));
  }
  if (stance == StepFoot::Stay) throw std::invalid_argument("kinematic estimator: the stance foot must be L or R");
  alpha_ = 1.0 - std::exp(-2.0 * std::numbers::pi * velocity_cutoff * dt_);
  attitude_.start(orientation.value_or(m.base_orientation), dt_, data_.model().gravity(), attitude);
  stance_ = stance;
  stance_sole_ = sole;
  velocity_.setZero();
  solve_kinematics(m);
  publish();
}

void KinematicComEstimator::set_stance(StepFoot stance) {
  if (stance == stance_ || stance == StepFoot::Stay) return;
  const double floor = stance_sole_.z();
  stance_sole_ += soles_.of(stance) - soles_.of(stance_);
  stance_sole_.z() = floor;
  stance_ = stance;
  publish();
}

void KinematicComEstimator::update(const RobotMeasurement& m) {
  const Eigen::Vector3d before = com_from(stance_);
  // The IMU (at the trunk's origin, 0 in the kinematics' frame) from the stance sole, trunk frame.
  attitude_.update(m.imu, attitude_.orientation().conjugate() * (trunk_ - soles_.of(stance_)));
  solve_kinematics(m);
  const Eigen::Vector3d difference = (com_from(stance_) - before) / dt_;
  velocity_ += alpha_ * (difference - velocity_);
  publish();
}

}  // namespace pedilab

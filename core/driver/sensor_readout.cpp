// SensorReadout: MuJoCo's sensor values into world-axis foot wrenches and the trunk IMU, the
// period's mean, the latency history, noise and bias, the feet's ZMPs.
#include "core/driver/sensor_readout.hpp"

#include <cmath>

namespace pedilab {

namespace {

using RowMajor3 = Eigen::Matrix<double, 3, 3, Eigen::RowMajor>;

// The wrench the foot passes up to the ankle link, world axes, torque about the site: the negative
// of what MuJoCo's sensors give (the parent's wrench on the site's body, site frame).
void foot_wrench(const mjData* d, const RobotSensors::ForceTorque& s, Eigen::Vector3d& force, Eigen::Vector3d& torque) {
  const Eigen::Map<const RowMajor3> rotation(d->site_xmat + 9 * s.site);
  force = -(rotation * Eigen::Map<const Eigen::Vector3d>(d->sensordata + s.force));
  torque = -(rotation * Eigen::Map<const Eigen::Vector3d>(d->sensordata + s.torque));
}

}  // namespace

SensorReadout::SensorReadout(const RobotSensors& sensors, double control_period, double max_latency)
    : sensors_(sensors) {
  const auto capacity = static_cast<std::size_t>(std::ceil(max_latency / control_period)) + 3;
  times_.assign(capacity, 0.0);
  readings_.assign(capacity, Reading::Zero());
  begin_period();
}

void SensorReadout::begin_period() {
  for (std::size_t f = 0; f < 2; ++f) {
    force_sum_[f].setZero();
    moment_sum_[f].setZero();
  }
  gyro_sum_.setZero();
  accelerometer_sum_.setZero();
  steps_ = 0;
}

void SensorReadout::accumulate(const mjModel*, const mjData* d) {
  Eigen::Vector3d force, torque;
  for (std::size_t f = 0; f < 2; ++f) {
    foot_wrench(d, sensors_.feet[f], force, torque);
    const Eigen::Map<const Eigen::Vector3d> point(d->site_xpos + 3 * sensors_.feet[f].site);
    force_sum_[f] += force;
    moment_sum_[f] += torque + point.cross(force);  // about the world origin: the sites move within a period
  }
  gyro_sum_ += Eigen::Map<const Eigen::Vector3d>(d->sensordata + sensors_.gyro);
  accelerometer_sum_ += Eigen::Map<const Eigen::Vector3d>(d->sensordata + sensors_.accelerometer);
  ++steps_;
}

void SensorReadout::reset(const mjModel* m, const mjData* d) {
  noise_.seed(perturbation_.noise_seed);
  size_ = 0;
  head_ = 0;
  begin_period();
  accumulate(m, d);
}

void SensorReadout::push(double time, const Reading& r) {
  const std::size_t capacity = times_.size();
  const std::size_t slot = (head_ + size_) % capacity;
  times_[slot] = time;
  readings_[slot] = r;
  if (size_ < capacity) {
    ++size_;
  } else {
    head_ = (head_ + 1) % capacity;
  }
}

void SensorReadout::delayed(double time, Reading& out) const {
  if (size_ == 0) {
    out.setZero();
    return;
  }
  const std::size_t capacity = times_.size();
  const auto at = [&](std::size_t i) { return (head_ + i) % capacity; };
  std::size_t newer = size_ - 1;  // the oldest entry after `time`, or the newest
  while (newer > 0 && times_[at(newer - 1)] >= time) --newer;
  if (newer == 0 || times_[at(newer)] <= time) {
    out = readings_[at(newer)];  // beyond the history's ends: held
    return;
  }
  const std::size_t a = at(newer - 1), b = at(newer);
  const double s = (time - times_[a]) / (times_[b] - times_[a]);
  out = (1.0 - s) * readings_[a] + s * readings_[b];
}

void SensorReadout::finish(const mjModel*, const mjData* d, double time, double ground_height, double contact_threshold,
                           RobotMeasurement& out) {
  if (steps_ > 0) {
    const double share = 1.0 / steps_;
    for (std::size_t f = 0; f < 2; ++f) {
      const Eigen::Map<const Eigen::Vector3d> point(d->site_xpos + 3 * sensors_.feet[f].site);
      const Eigen::Vector3d force = share * force_sum_[f];
      const auto i = static_cast<Eigen::Index>(9 * f);
      reading_.segment<3>(i) = point;
      reading_.segment<3>(i + 3) = force;
      reading_.segment<3>(i + 6) = share * moment_sum_[f] - point.cross(force);
    }
    reading_.segment<3>(kGyro) = share * gyro_sum_;
    reading_.segment<3>(kAccelerometer) = share * accelerometer_sum_;
    push(time, reading_);
  }
  delayed(time - perturbation_.latency, sensed_);
  const SensorPerturbation& p = perturbation_;
  if (p.force_sd > 0.0 || p.torque_sd > 0.0 || p.gyro_sd > 0.0 || p.accelerometer_sd > 0.0) {
    // A fixed order of draws: left force, left torque, right force, right torque, gyro, accelerometer.
    for (int f = 0; f < 2; ++f) {
      for (int k = 0; k < 3; ++k) sensed_(9 * f + 3 + k) += p.force_sd * noise_.next();
      for (int k = 0; k < 3; ++k) sensed_(9 * f + 6 + k) += p.torque_sd * noise_.next();
    }
    for (int k = 0; k < 3; ++k) sensed_(kGyro + k) += p.gyro_sd * noise_.next();
    for (int k = 0; k < 3; ++k) sensed_(kAccelerometer + k) += p.accelerometer_sd * noise_.next();
  }
  sensed_.segment<3>(kGyro) += p.gyro_bias;
  sensed_.segment<3>(kAccelerometer) += p.accelerometer_bias;
  publish(sensed_, ground_height, contact_threshold, out);
  begin_period();
}

void SensorReadout::publish(const Reading& r, double ground_height, double contact_threshold,
                            RobotMeasurement& out) const {
  double fz_sum = 0.0;
  Eigen::Vector2d weighted = Eigen::Vector2d::Zero();
  for (int f = 0; f < 2; ++f) {
    FootMeasurement& foot = f == 0 ? out.left : out.right;
    FootWrench& w = foot.wrench;
    w.position = r.segment<3>(9 * f);
    w.force = r.segment<3>(9 * f + 3);
    w.torque = r.segment<3>(9 * f + 6);
    foot.cop_defined = w.force.z() > contact_threshold;
    if (!foot.cop_defined) {
      foot.cop.setZero();
      continue;
    }
    // The point on the floor plane about which the sensed wrench's horizontal moment vanishes.
    const double d = w.position.z() - ground_height;
    foot.cop = w.position.head<2>() +
               Eigen::Vector2d(-w.torque.y() - w.force.x() * d, w.torque.x() - w.force.y() * d) / w.force.z();
    fz_sum += w.force.z();
    weighted += w.force.z() * foot.cop;
  }
  out.zmp_sensed_defined = fz_sum > 0.0;
  out.zmp_sensed = out.zmp_sensed_defined ? Eigen::Vector2d(weighted / fz_sum) : Eigen::Vector2d::Zero();
  out.imu.gyro = r.segment<3>(kGyro);
  out.imu.accelerometer = r.segment<3>(kAccelerometer);
}

}  // namespace pedilab

// Error, margin, slip and torque figures over a drive's recorded samples.
#include "core/driver/drive_metrics.hpp"

#include <cmath>
#include <limits>

#include "core/metrics/margin_profile.hpp"

namespace pedilab {

namespace {

// The slip of one sole: the horizontal distance from where its current loaded phase began.
struct SlipTracker {
  bool loaded = false;
  Eigen::Vector2d anchor = Eigen::Vector2d::Zero();
  double update(bool now_loaded, const Eigen::Vector3d& sole) {
    if (now_loaded && !loaded) anchor = sole.head<2>();
    loaded = now_loaded;
    return loaded ? (sole.head<2>() - anchor).norm() : 0.0;
  }
};

}  // namespace

DriveMetrics measure_drive(const RobotModel& model, const DriveResult& result, double contact_threshold) {
  DriveMetrics m;
  const double dt = result.control_period;
  const SoleGeometry sole = model.sole_geometry();
  const auto joints = model.joints();
  for (const RobotJoint& joint : joints) m.torque_peaks.emplace_back(joint);
  double zmp_square_sum = 0.0, com_square_sum = 0.0;
  std::size_t zmp_count = 0;
  m.zmp_margin.min = std::numeric_limits<double>::infinity();
  SlipTracker left, right;
  MarginProfile profile;
  profile.reserve(result.samples.size());
  const DriveSample* previous_motion_sample = nullptr;
  for (std::size_t k = 0; k < result.samples.size(); ++k) {
    const DriveSample& s = result.samples[k];
    if (s.holding) continue;
    const double t = s.planned.t;
    ++m.samples;
    m.duration = t;
    if (s.self_contact) m.self_contact_time += dt;
    const double com_error = (s.com.position - s.planned.com).norm();
    com_square_sum += com_error * com_error;
    if (com_error > m.com_error_max) {
      m.com_error_max = com_error;
      m.com_error_max_time = t;
    }
    if (s.zmp_defined) {
      const double e = (s.zmp - s.planned.zmp).norm();
      zmp_square_sum += e * e;
      ++zmp_count;
      if (e > m.zmp_error_max) {
        m.zmp_error_max = e;
        m.zmp_error_max_time = t;
      }
    } else {
      m.zmp_undefined_time += dt;
    }
    const SupportRegion region = support_region(s.planned, sole);
    const double margin = s.zmp_defined ? region.signed_distance(s.zmp) : 0.0;
    if (s.zmp_defined && margin < m.zmp_margin.min) {
      m.zmp_margin.min = margin;
      m.zmp_margin.min_time = t;
    }
    // The step ending at this sample, against the region planned for its end.
    const DriveSample* before = previous_motion_sample;
    const double step = before ? t - before->planned.t : dt;
    if (!s.zmp_defined || (before && !before->zmp_defined)) {
      profile.add_undefined(step);  // the floor does not carry the robot
    } else {
      profile.add(step, before ? region.signed_distance(before->zmp) : margin, margin);
    }
    previous_motion_sample = &s;
    for (double slip : {left.update(s.left_force >= contact_threshold, s.left_sole),
                        right.update(s.right_force >= contact_threshold, s.right_sole)}) {
      if (slip > m.foot_slip_max) {
        m.foot_slip_max = slip;
        m.foot_slip_max_time = t;
      }
    }
    const Eigen::Matrix3d trunk = s.base_orientation.normalized().toRotationMatrix();
    m.trunk_yaw_end = std::atan2(trunk(1, 0), trunk(0, 0));
    m.planned_heading_end = s.planned.feet.heading();
    m.heading_error_end = yaw_difference(m.trunk_yaw_end, m.planned_heading_end);
    m.heading_error_max = std::max(m.heading_error_max, std::abs(m.heading_error_end));
    const auto tau = result.torques.col(static_cast<Eigen::Index>(k));
    for (std::size_t j = 0; j < joints.size(); ++j) m.torque_peaks[j].add(joints[j].torque_limit, tau(static_cast<Eigen::Index>(j)), t);
  }
  if (m.samples > 0) m.com_error_rms = std::sqrt(com_square_sum / static_cast<double>(m.samples));
  if (zmp_count > 0) m.zmp_error_rms = std::sqrt(zmp_square_sum / static_cast<double>(zmp_count));
  if (zmp_count == 0) m.zmp_margin.min = 0.0;
  m.zmp_margin.violation_time = profile.violation_time();
  m.zmp_margin.violation_integral = profile.violation_integral();
  m.zmp_margin.p5 = zmp_count > 0 ? profile.percentile(0.05) : 0.0;
  const TorqueRatioMax worst(m.torque_peaks);
  m.torque_ratio_max = worst.ratio;
  m.torque_ratio_max_joint = worst.joint;
  m.torque_ratio_max_limit = worst.limit;
  m.torque_ratio_max_limit_source = worst.limit_source;
  m.landings = measure_landings(result, model.total_mass() * model.gravity());
  m.sensing = measure_sensing(result, model.gravity());
  m.balance = measure_balance(model, result, contact_threshold);
  m.task = measure_task(model, result, m.landings);
  return m;
}

}  // namespace pedilab

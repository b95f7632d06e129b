// Run metrics from the inverse-dynamics series: ZMP error, margin and violation, fz, torque peaks.
#include "core/whole_body/whole_body_metrics.hpp"

#include <cmath>
#include <limits>

#include "core/metrics/margin_profile.hpp"

namespace pedilab {

void measure_dynamics(const RobotModel& model, std::span<const WholeBodyTarget> targets,
                      const DynamicsSeries& dynamics, WholeBodyMetrics& metrics) {
  const std::size_t n = targets.size();
  metrics.samples = n;
  metrics.duration = n > 1 ? targets.back().t - targets.front().t : 0.0;
  const SoleGeometry sole = model.sole_geometry();
  const auto weight = [&](std::size_t k) {
    const double before = k > 0 ? targets[k].t - targets[k - 1].t : 0.0;
    const double after = k + 1 < n ? targets[k + 1].t - targets[k].t : 0.0;
    return 0.5 * (before + after);
  };

  double squared_sum = 0.0;
  double defined_time = 0.0;
  metrics.zmp_error_max = 0.0;
  metrics.zmp_margin.min = std::numeric_limits<double>::infinity();
  metrics.zmp_seam_jump_max = 0.0;
  metrics.fz_min = std::numeric_limits<double>::infinity();
  metrics.fz_nonpositive_samples = 0;
  metrics.base_residual_max = 0.0;
  MarginProfile profile;
  profile.reserve(n);
  double previous_margin = 0.0;
  for (std::size_t k = 0; k < n; ++k) {
    const auto c = static_cast<Eigen::Index>(k);
    const double t = targets[k].t;
    const double fz = dynamics.fz(c);
    if (fz < metrics.fz_min) {
      metrics.fz_min = fz;
      metrics.fz_min_time = t;
    }
    metrics.base_residual_max = std::max(metrics.base_residual_max, dynamics.base_residual(c));
    const bool defined = dynamics.zmp_defined[k] != 0;
    double margin = 0.0;
    if (defined) {
      const Eigen::Vector2d zmp = dynamics.zmp.col(c);
      const double error = (zmp - targets[k].zmp).norm();
      squared_sum += weight(k) * error * error;
      defined_time += weight(k);
      if (error > metrics.zmp_error_max) {
        metrics.zmp_error_max = error;
        metrics.zmp_error_max_time = t;
      }
      margin = support_region(targets[k], sole).signed_distance(zmp);
      if (margin < metrics.zmp_margin.min) {
        metrics.zmp_margin.min = margin;
        metrics.zmp_margin.min_time = t;
      }
    } else {
      ++metrics.fz_nonpositive_samples;
    }
    if (k > 0) {
      const bool previous_defined = dynamics.zmp_defined[k - 1] != 0;
      if (targets[k].stretch == targets[k - 1].stretch) {
        const double duration = t - targets[k - 1].t;
        if (defined && previous_defined) {
          profile.add(duration, previous_margin, margin);
        } else {
          profile.add_undefined(duration);
        }
      } else if (targets[k].interval != targets[k - 1].interval && defined && previous_defined) {
        const Eigen::Vector2d jump = dynamics.zmp.col(c) - dynamics.zmp.col(c - 1);
        metrics.zmp_seam_jump_max = std::max(metrics.zmp_seam_jump_max, jump.norm());
      }
    }
    previous_margin = margin;
  }
  metrics.zmp_error_rms = defined_time > 0.0 ? std::sqrt(squared_sum / defined_time) : 0.0;
  metrics.zmp_margin.p5 = profile.percentile(0.05);
  metrics.zmp_margin.violation_time = profile.violation_time();
  metrics.zmp_margin.violation_integral = profile.violation_integral();

  const auto joints = model.joints();
  metrics.torque_peaks.clear();
  for (std::size_t j = 0; j < joints.size(); ++j) {
    TorquePeak& peak = metrics.torque_peaks.emplace_back(joints[j]);
    for (std::size_t k = 0; k < n; ++k) {
      peak.add(joints[j].torque_limit, dynamics.torques(static_cast<Eigen::Index>(j), static_cast<Eigen::Index>(k)),
               targets[k].t);
    }
  }
  const TorqueRatioMax worst(metrics.torque_peaks);
  metrics.torque_ratio_max = worst.ratio;
  metrics.torque_ratio_max_joint = worst.joint;
  metrics.torque_ratio_max_limit = worst.limit;
  metrics.torque_ratio_max_limit_source = worst.limit_source;
  metrics.joints_over_rating = worst.joints_over;
}

}  // namespace pedilab

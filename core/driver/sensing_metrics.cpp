// Sensed against true ZMP, estimated against true COM, DCM and trunk attitude.
#include "core/driver/sensing_metrics.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace pedilab {

namespace {

struct RmsMax {
  double sum2 = 0.0, max = 0.0;
  int n = 0;
  void add(double e) {
    sum2 += e * e;
    max = std::max(max, e);
    ++n;
  }
  double rms() const { return n > 0 ? std::sqrt(sum2 / n) : 0.0; }
};

Eigen::Vector2d true_dcm(const DriveSample& s, double gravity, double ground) {
  const double height = s.com.position.z() - ground;
  const Eigen::Vector2d c = s.com.position.head<2>();
  return height > 0.0 ? Eigen::Vector2d(c + s.com.velocity.head<2>() / std::sqrt(gravity / height)) : c;
}

}  // namespace

SensingMetrics measure_sensing(const DriveResult& r, double gravity) {
  SensingMetrics m;
  RmsMax zmp, com, dcm, attitude;
  std::size_t first = r.samples.size(), last = 0;  // the motion's samples
  for (std::size_t k = 0; k < r.samples.size(); ++k) {
    const DriveSample& s = r.samples[k];
    if (s.holding) continue;
    first = std::min(first, k);
    last = k;
    if (s.zmp_sensed_defined && s.zmp_defined) zmp.add((s.zmp_sensed - s.zmp).norm());
    if (!s.zmp_sensed_defined) m.zmp_sensed_undefined_time += r.control_period;
    com.add((s.estimated_com.position - s.com.position).norm());
    dcm.add((s.estimated_dcm - true_dcm(s, gravity, r.ground_height)).norm());
    attitude.add(s.estimated_orientation.angularDistance(s.base_orientation));
    const double cos_tilt = (s.estimated_orientation * Eigen::Vector3d::UnitZ()).dot(s.base_orientation * Eigen::Vector3d::UnitZ());
    m.tilt_error_max = std::max(m.tilt_error_max, std::acos(std::clamp(cos_tilt, -1.0, 1.0)));
  }
  m.zmp_difference_rms = zmp.rms();
  m.zmp_difference_max = zmp.max;
  m.com_error_rms = com.rms();
  m.com_error_max = com.max;
  m.dcm_error_rms = dcm.rms();
  m.dcm_error_max = dcm.max;
  m.attitude_error_rms = attitude.rms();
  m.attitude_error_max = attitude.max;
  // The estimate at t + lag against the truth at t.
  if (first < last) {
    const int max_shift = std::min(static_cast<int>(std::lround(0.05 / r.control_period)), static_cast<int>(last - first));
    double best = std::numeric_limits<double>::infinity();
    for (int shift = 0; shift <= max_shift; ++shift) {
      double sum2 = 0.0;
      for (std::size_t k = first; k + static_cast<std::size_t>(shift) <= last; ++k) {
        const Eigen::Vector2d truth = true_dcm(r.samples[k], gravity, r.ground_height);
        sum2 += (r.samples[k + static_cast<std::size_t>(shift)].estimated_dcm - truth).squaredNorm();
      }
      const double rms = std::sqrt(sum2 / static_cast<double>(last - first + 1 - static_cast<std::size_t>(shift)));
      if (rms < best) {
        best = rms;
        m.dcm_lag = shift * r.control_period;
      }
    }
  }
  return m;
}

}  // namespace pedilab

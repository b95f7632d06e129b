#include "core/driver/balance_metrics.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <optional>
#include <vector>

#include "core/geometry/support_region.hpp"

namespace pedilab {

BalanceMetrics measure_balance(const RobotModel& model, const DriveResult& result, double contact_threshold) {
  BalanceMetrics m;
  const double dt = result.control_period;
  const SoleGeometry sole = model.sole_geometry();
  std::vector<double> capture;
  capture.reserve(result.samples.size());
  m.cop_margin_min = std::numeric_limits<double>::infinity();
  m.capture_margin_min = std::numeric_limits<double>::infinity();
  // The hull of the soles whose normal force is above `threshold` (nullopt: none is).
  const auto soles_above = [&](const DriveSample& s, double threshold) -> std::optional<SupportRegion> {
    const bool left = s.left_force > threshold, right = s.right_force > threshold;
    if (left && right) {
      return SupportRegion::hull_of_soles(s.left_sole.head<2>(), s.right_sole.head<2>(), sole, s.left_sole_yaw,
                                          s.right_sole_yaw);
    }
    if (left) return SupportRegion::sole(s.left_sole.head<2>(), sole, s.left_sole_yaw);
    if (right) return SupportRegion::sole(s.right_sole.head<2>(), sole, s.right_sole_yaw);
    return std::nullopt;
  };
  for (const DriveSample& s : result.samples) {
    if (s.holding) continue;
    const std::optional<SupportRegion> support = soles_above(s, contact_threshold - 1e-12);
    if (!support) {
      m.unsupported_time += dt;
      continue;
    }
    // The CoP includes every contact force, however light: against every sole touching.
    if (s.zmp_defined) {
      const double cop = soles_above(s, 0.0)->signed_distance(s.zmp);
      m.cop_margin_min = std::min(m.cop_margin_min, cop);
      if (cop < kEdgeBand) m.cop_edge_time += dt;
    }
    const double height = s.com.position.z() - result.ground_height;
    const double omega = std::sqrt(model.gravity() / std::max(height, 1e-3));
    const Eigen::Vector2d dcm = s.com.position.head<2>() + s.com.velocity.head<2>() / omega;
    const double margin = support->signed_distance(dcm);
    capture.push_back(margin);
    if (margin < m.capture_margin_min) {
      m.capture_margin_min = margin;
      m.capture_margin_min_time = s.planned.t;
    }
  }
  if (!std::isfinite(m.cop_margin_min)) m.cop_margin_min = 0.0;
  if (capture.empty()) {
    m.capture_margin_min = 0.0;
    return m;
  }
  // The 5th percentile, nearest rank.
  const auto rank = static_cast<std::size_t>(std::floor(0.05 * static_cast<double>(capture.size() - 1)));
  std::nth_element(capture.begin(), capture.begin() + static_cast<std::ptrdiff_t>(rank), capture.end());
  m.capture_margin_p5 = capture[rank];
  return m;
}

}  // namespace pedilab

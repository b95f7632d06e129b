#include "core/planning/state.hpp"

#include <cmath>
#include <numbers>

namespace pedilab {

double yaw_difference(double a, double b) {
  const double d = std::remainder(a - b, 2.0 * std::numbers::pi);  // [-pi, pi]
  return d == -std::numbers::pi ? std::numbers::pi : d;
}

Eigen::Quaterniond heading_rotation(double yaw) {
  if (yaw == 0.0) return Eigen::Quaterniond::Identity();  // exactly: the IK's identity fast path
  return Eigen::Quaterniond(Eigen::AngleAxisd(yaw, Eigen::Vector3d::UnitZ()));
}

double Feet::heading() const { return right_yaw + 0.5 * yaw_difference(left_yaw, right_yaw); }

}  // namespace pedilab

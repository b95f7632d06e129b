#pragma once
// A joint's torque over a run against its own limit (RobotJoint::torque_limit), and the joint that
// comes closest to its limit: the torque figures of the whole-body check and of a drive.

#include <cmath>
#include <span>
#include <string>
#include <vector>

#include "core/robot/robot_model.hpp"

namespace pedilab {

struct TorquePeak {
  std::string joint;
  double peak = 0.0;         // max |tau| [N m]
  double time = 0.0;         // when [s]
  double ratio = 0.0;        // max over the samples of |tau| / the limit on tau's side
  double ratio_time = 0.0;   // when [s]
  double limit = 0.0;        // that limit [N m], a magnitude
  std::string limit_source;  // TorqueLimit::source

  // Before the first sample: the joint's name and its limit on the positive side.
  explicit TorquePeak(const RobotJoint& j = {})
      : joint(j.name), limit(j.torque_limit.upper), limit_source(j.torque_limit.source) {}
  void add(const TorqueLimit& limit_of_joint, double tau, double t) {
    if (std::abs(tau) > peak) {
      peak = std::abs(tau);
      time = t;
    }
    const double r = limit_of_joint.ratio(tau);
    if (r > ratio) {
      ratio = r;
      ratio_time = t;
      limit = limit_of_joint.bound(tau);
    }
  }
};

// The joint with the largest ratio (the first of equals; none while every ratio is 0).
struct TorqueRatioMax {
  double ratio = 0.0;
  std::string joint;
  double limit = 0.0;        // [N m]
  std::string limit_source;
  std::size_t joints_over = 0;  // joints whose ratio exceeds 1

  explicit TorqueRatioMax(std::span<const TorquePeak> peaks = {}) {
    for (const TorquePeak& p : peaks) {
      if (p.ratio > 1.0) ++joints_over;
      if (p.ratio <= ratio) continue;
      ratio = p.ratio;
      joint = p.joint;
      limit = p.limit;
      limit_source = p.limit_source;
    }
  }
};

}  // namespace pedilab

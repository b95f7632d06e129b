#include "core/stabiliser/stabiliser.hpp"

#include <cmath>

#include <fmt/format.h>

namespace pedilab {

namespace {

bool finite(const Eigen::Quaterniond& q) { return q.coeffs().allFinite(); }

// The first non-finite field of the inputs, or nullptr.
const char* non_finite_input(const BalanceReference& r, const BalanceMeasurement& m) {
  if (!std::isfinite(r.t) || !r.com.allFinite() || !r.com_velocity.allFinite() || !r.com_acceleration.allFinite()) {
    return "reference COM";
  }
  if (!r.zmp.allFinite()) return "reference ZMP";
  if (!r.feet.left.allFinite() || !r.feet.right.allFinite()) return "reference feet";
  if (!m.com.position.allFinite() || !m.com.velocity.allFinite() || !(m.omega > 0.0) || !std::isfinite(m.omega)) {
    return "estimated COM";
  }
  for (const SensedFoot& f : m.feet) {
    if (!f.sole_centre.allFinite() || !f.sensor_position.allFinite() || !f.force.allFinite() || !f.torque.allFinite()) {
      return "foot sensors";
    }
  }
  if (!m.zmp.allFinite() || !finite(m.trunk_orientation) || !m.gyro.allFinite()) return "IMU or sensed ZMP";
  return nullptr;
}

const char* non_finite_output(const BalanceCommand& c) {
  if (!c.com.allFinite()) return "com";
  if (!c.feet.left.allFinite() || !c.feet.right.allFinite()) return "feet";
  if (!finite(c.foot_orientation[0]) || !finite(c.foot_orientation[1])) return "foot orientation";
  if (!c.desired_zmp.allFinite() || !c.dcm_error.allFinite() || !c.com_offset.allFinite() ||
      !c.foot_tilt[0].allFinite() || !c.foot_tilt[1].allFinite() || !std::isfinite(c.foot_height_difference)) {
    return "signals";
  }
  return nullptr;
}

}  // namespace

double StabiliserSettings::omega() const { return std::sqrt(gravity / com_height); }

void check_stabiliser_settings(const StabiliserSettings& s) {
  const auto positive = [](double v) { return std::isfinite(v) && v > 0.0; };
  if (!positive(s.mass)) throw std::invalid_argument(fmt::format("stabiliser settings: mass must be > 0, is {}", s.mass));
  if (!positive(s.gravity)) throw std::invalid_argument(fmt::format("stabiliser settings: gravity must be > 0, is {}", s.gravity));
  if (!positive(s.control_period)) {
    throw std::invalid_argument(fmt::format("stabiliser settings: control_period must be > 0, is {}", s.control_period));
  }
  if (!positive(s.com_height)) {
    throw std::invalid_argument(fmt::format("stabiliser settings: com_height must be > 0, is {}", s.com_height));
  }
  if (!positive(s.sole.length) || !positive(s.sole.width)) {
    throw std::invalid_argument("stabiliser settings: the sole rectangle is not set");
  }
  for (std::size_t f = 0; f < 2; ++f) {
    if (!s.ankle_from_sole[f].allFinite() || !(s.ankle_limits[f].roll >= 0.0) || !(s.ankle_limits[f].pitch >= 0.0) ||
        !(s.ankle_stiffness[f].roll >= 0.0) || !(s.ankle_stiffness[f].pitch >= 0.0)) {
      throw std::invalid_argument(fmt::format("stabiliser settings: the {} ankle is not set", f == 0 ? "left" : "right"));
    }
  }
}

std::unique_ptr<StabiliserWorkspace> Stabiliser::make_workspace() const {
  std::unique_ptr<StabiliserWorkspace> workspace = new_workspace();
  workspace->owner_ = this;
  return workspace;
}

void Stabiliser::check_owner(const StabiliserWorkspace& workspace) const {
  if (workspace.owner_ != this) {
    throw ForeignWorkspace("Stabiliser: the workspace was made by another stabiliser; use this stabiliser's make_workspace()");
  }
}

void Stabiliser::reset(const BalanceReference& reference, const BalanceMeasurement& measured,
                       StabiliserWorkspace& workspace) const {
  check_owner(workspace);
  if (const char* field = non_finite_input(reference, measured)) {
    throw StabiliserError(fmt::format("t = {} s: stabiliser input {} is not finite", reference.t, field));
  }
  restart(reference, measured, workspace);
}

void Stabiliser::step(const BalanceReference& reference, const BalanceMeasurement& measured,
                      StabiliserWorkspace& workspace, BalanceCommand& out) const {
  check_owner(workspace);
  if (const char* field = non_finite_input(reference, measured)) {
    throw StabiliserError(fmt::format("t = {} s: stabiliser input {} is not finite", reference.t, field));
  }
  pass_through(reference, out);
  correct(reference, measured, workspace, out);
  if (const char* field = non_finite_output(out)) {
    throw StabiliserError(fmt::format("t = {} s: the stabiliser's {} is not finite", reference.t, field));
  }
}

void pass_through(const BalanceReference& reference, BalanceCommand& out) {
  out.com = reference.com;
  out.feet = reference.feet;
  out.foot_orientation = {heading_rotation(reference.feet.left_yaw), heading_rotation(reference.feet.right_yaw)};
  out.single_support = reference.single_support;
  out.support = reference.support;
  out.desired_zmp = reference.zmp;
  out.dcm_error.setZero();
  out.com_offset.setZero();
  out.foot_tilt = {Eigen::Vector2d::Zero(), Eigen::Vector2d::Zero()};
  out.foot_height_difference = 0.0;
  out.zmp_saturated = false;
}

}  // namespace pedilab

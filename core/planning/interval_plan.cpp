#include "core/planning/interval_plan.hpp"

#include <cmath>
#include <numbers>

#include <fmt/format.h>

namespace pedilab {

namespace {

// The smooth 0 -> 1 profile u - sin(2 pi u) / (2 pi) of eq. (9), (27), (28) and its derivatives.
Eigen::Vector3d smooth_step(double u) {
  constexpr double two_pi = 2.0 * std::numbers::pi;
  return {u - std::sin(two_pi * u) / two_pi, 1.0 - std::cos(two_pi * u),
          two_pi * std::sin(two_pi * u)};
}

}  // namespace

Eigen::Vector3d VerticalProfile::evaluate(double t) const {
  const Eigen::Vector3d s = smooth_step(t / duration);
  const double dz = end - start;
  return {start + dz * s(0), dz * s(1) / duration, dz * s(2) / (duration * duration)};
}

Eigen::Matrix<double, 2, 3> SwingMotion::horizontal(double t) const {
  Eigen::Matrix<double, 2, 3> h = Eigen::Matrix<double, 2, 3>::Zero();
  const double swing = duration - lift_off;
  if (!active || t <= lift_off || !(swing > 0.0)) {
    h.col(0) = start.head<2>();
    return h;
  }
  if (t > duration) {
    h.col(0) = target.head<2>();
    return h;
  }
  if (retargeted && t >= retarget_time) {
    const double s = t - retarget_time;
    const double s2 = s * s, s3 = s2 * s, s4 = s3 * s, s5 = s4 * s;
    const Eigen::Matrix<double, 6, 2>& c = retarget_path;
    h.col(0) = (c.row(0) + c.row(1) * s + c.row(2) * s2 + c.row(3) * s3 + c.row(4) * s4 + c.row(5) * s5).transpose();
    h.col(1) = (c.row(1) + 2 * c.row(2) * s + 3 * c.row(3) * s2 + 4 * c.row(4) * s3 + 5 * c.row(5) * s4).transpose();
    h.col(2) = (2 * c.row(2) + 6 * c.row(3) * s + 12 * c.row(4) * s2 + 20 * c.row(5) * s3).transpose();
    return h;
  }
  const Eigen::Vector3d p = smooth_step((t - lift_off) / swing);
  const Eigen::Vector2d move = (retargeted ? profile_target : Eigen::Vector2d(target.head<2>())) - start.head<2>();
  h.col(0) = start.head<2>() + move * p(0);
  h.col(1) = move * (p(1) / swing);  // as the rate in velocity(): the same rounding
  h.col(2) = move * p(2) / (swing * swing);
  return h;
}

Eigen::Vector3d SwingMotion::position(double t) const {
  if (!active || t <= lift_off) return start;
  if (t >= duration) return target;
  const double u = (t - lift_off) / (duration - lift_off);
  Eigen::Vector3d p;
  p.head<2>() = horizontal(t).col(0);
  p.z() = start.z() + (target.z() - start.z()) * smooth_step(u)(0) +
          0.5 * height * (1.0 - std::cos(2.0 * std::numbers::pi * u));
  return p;
}

double SwingMotion::yaw(double t) const {
  if (!active || t <= lift_off) return start_yaw;
  if (t >= duration) return target_yaw;
  const double u = (t - lift_off) / (duration - lift_off);
  return start_yaw + yaw_difference(target_yaw, start_yaw) * smooth_step(u)(0);
}

Eigen::Vector3d SwingMotion::velocity(double t) const {
  const double swing = duration - lift_off;
  if (!active || !(swing > 0.0) || t < lift_off || t > duration) return Eigen::Vector3d::Zero();
  const double u = (t - lift_off) / swing;
  const double rate = smooth_step(u)(1) / swing;  // d/dt of u - sin(2 pi u) / (2 pi)
  Eigen::Vector3d v;
  v.head<2>() = horizontal(t).col(1);
  v.z() = (target.z() - start.z()) * rate + height * std::numbers::pi * std::sin(2.0 * std::numbers::pi * u) / swing;
  return v;
}

void SwingMotion::retarget(double t, const Eigen::Vector2d& landing) {
  if (!active || !(t < duration)) return;
  if (t <= lift_off) {  // still standing: the profile as planned, to the new landing
    target.head<2>() = landing;
    return;
  }
  const Eigen::Matrix<double, 2, 3> now = horizontal(t);
  const double D = duration - t;
  const Eigen::Vector2d h = landing - now.col(0);
  const Eigen::Vector2d v0 = now.col(1), a0 = now.col(2);
  // The quintic from (p0, v0, a0) at 0 to (landing, 0, 0) at D.
  retarget_path.row(0) = now.col(0).transpose();
  retarget_path.row(1) = v0.transpose();
  retarget_path.row(2) = (0.5 * a0).transpose();
  retarget_path.row(3) = ((20.0 * h - 12.0 * v0 * D - 3.0 * a0 * D * D) / (2.0 * D * D * D)).transpose();
  retarget_path.row(4) = ((-30.0 * h + 16.0 * v0 * D + 3.0 * a0 * D * D) / (2.0 * D * D * D * D)).transpose();
  retarget_path.row(5) = ((12.0 * h - 6.0 * v0 * D - a0 * D * D) / (2.0 * D * D * D * D * D)).transpose();
  if (!retargeted) profile_target = target.head<2>();
  retarget_time = t;
  retargeted = true;
  target.head<2>() = landing;
}

BoundaryValues trajectory_boundary(const AxisTrajectory& trajectory) {
  const AxisSample begin = trajectory.evaluate(0.0);
  const AxisSample end = trajectory.evaluate(trajectory.duration());
  return {begin.zmp, end.zmp, end.position, end.velocity};
}

PlanSample IntervalPlan::sample(double t) const {
  PlanSample out;
  for (int a = 0; a < 2; ++a) {
    const AxisSample s = axes[static_cast<std::size_t>(a)].trajectory.evaluate(t);
    out.com(a) = s.position;
    out.com_velocity(a) = s.velocity;
    out.com_acceleration(a) = s.acceleration;
    out.zmp(a) = s.zmp;
  }
  const Eigen::Vector3d z = vertical.evaluate(t);
  out.com.z() = z(0);
  out.com_velocity.z() = z(1);
  out.com_acceleration.z() = z(2);
  out.feet = start.feet;
  if (swing.active) {
    out.feet.of(swing.foot) = swing.position(t);
    out.feet.yaw_of(swing.foot) = swing.yaw(t);
  }
  out.single_support = swing.active && t > lift_off_time;
  out.support = out.single_support ? other_foot(swing.foot) : StepFoot::Stay;
  return out;
}

SupportRegion IntervalPlan::support_region(double t, const SoleGeometry& sole) const {
  if (swing.active && t > lift_off_time) return sole_region(start.feet, other_foot(swing.foot), sole);
  return double_support_region(start.feet, sole);
}

PlannerState IntervalPlan::end_state() const {
  // The planned goal state is the trajectory's state at T (the conformance suite checks it to
  // 1e-12), and eq. (9) ends at rest at com_height: only the ZMP at T is evaluated.
  PlannerState next;
  next.com.position << axes[0].planned.com_end, axes[1].planned.com_end, vertical.end;
  next.com.velocity << axes[0].planned.velocity_end, axes[1].planned.velocity_end, 0.0;
  next.feet = feet_end;
  // The LIPM acceleration w^2 (x - zmp) at T, for planners that continue it.
  next.com_acceleration = Eigen::Vector2d(omega * omega * (axes[0].planned.com_end - axes[0].trajectory.zmp(T)),
                                          omega * omega * (axes[1].planned.com_end - axes[1].trajectory.zmp(T)));
  return next;
}

void PlanDiagnostics::merge(const SolveDiagnostics& part) {
  iterations += part.iterations;
  if (!(part.constraint_violation <= constraint_violation)) constraint_violation = part.constraint_violation;
  if (status == SolveStatus::Solved) {
    status = part.status;
    detail = part.detail;
  }
}

std::string outcome_detail(const PlanDiagnostics& d) {
  if (d.status != SolveStatus::Diverged) return d.detail;
  const ComExcursion& e = d.com_excursion;
  return fmt::format("the COM {:.3f} m from the support region at t = {:.3f} s, beyond the reach {:.3f} m", e.distance,
                     e.time, e.reach);
}

std::string describe_outcome(const PlanDiagnostics& d) {
  return fmt::format("{}: {}", to_string(d.status), outcome_detail(d));
}

}  // namespace pedilab

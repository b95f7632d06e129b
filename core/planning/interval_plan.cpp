#include "core/planning/interval_plan.hpp"

#include <algorithm>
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

// The quintic from (position, velocity, acceleration) `now` (columns) at 0 to `end` at rest at D:
// rows the coefficients of s^0..5, one column per coordinate.
template <int N>
Eigen::Matrix<double, 6, N> quintic_to_rest(const Eigen::Matrix<double, N, 3>& now, const Eigen::Matrix<double, N, 1>& end,
                                            double D) {
  const Eigen::Matrix<double, N, 1> h = end - now.col(0);
  const Eigen::Matrix<double, N, 1> v0 = now.col(1), a0 = now.col(2);
  Eigen::Matrix<double, 6, N> c;
  c.row(0) = now.col(0).transpose();
  c.row(1) = v0.transpose();
  c.row(2) = (0.5 * a0).transpose();
  c.row(3) = ((20.0 * h - 12.0 * v0 * D - 3.0 * a0 * D * D) / (2.0 * D * D * D)).transpose();
  c.row(4) = ((-30.0 * h + 16.0 * v0 * D + 3.0 * a0 * D * D) / (2.0 * D * D * D * D)).transpose();
  c.row(5) = ((12.0 * h - 6.0 * v0 * D - a0 * D * D) / (2.0 * D * D * D * D * D)).transpose();
  return c;
}

// A quintic's position, velocity and acceleration (columns) at s.
template <int N>
Eigen::Matrix<double, N, 3> quintic_at(const Eigen::Matrix<double, 6, N>& c, double s) {
  const double s2 = s * s, s3 = s2 * s, s4 = s3 * s, s5 = s4 * s;
  Eigen::Matrix<double, N, 3> q;
  q.col(0) = (c.row(0) + c.row(1) * s + c.row(2) * s2 + c.row(3) * s3 + c.row(4) * s4 + c.row(5) * s5).transpose();
  q.col(1) = (c.row(1) + 2 * c.row(2) * s + 3 * c.row(3) * s2 + 4 * c.row(4) * s3 + 5 * c.row(5) * s4).transpose();
  q.col(2) = (2 * c.row(2) + 6 * c.row(3) * s + 12 * c.row(4) * s2 + 20 * c.row(5) * s3).transpose();
  return q;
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
  if (t > lands_at()) {
    h.col(0) = target.head<2>();
    return h;
  }
  if (retargeted && t >= retarget_time) return quintic_at<2>(retarget_path, t - retarget_time);
  const Eigen::Vector3d p = smooth_step((t - lift_off) / swing);
  const Eigen::Vector2d move = (retargeted ? profile_target : Eigen::Vector2d(target.head<2>())) - start.head<2>();
  h.col(0) = start.head<2>() + move * p(0);
  h.col(1) = move * (p(1) / swing);  // as the rate in velocity(): the same rounding
  h.col(2) = move * p(2) / (swing * swing);
  return h;
}

Eigen::Matrix<double, 2, 3> SwingMotion::height_and_yaw(double t) const {
  if (retimed && t >= retime_time) {
    Eigen::Matrix<double, 2, 3> q = quintic_at<2>(retime_path, t - retime_time);
    const double floor = std::min(start.z(), target.z());
    if (q(0, 0) < floor) q.row(0) << floor, 0.0, 0.0;  // a short descent's quintic may dip below the landing
    return q;
  }
  constexpr double two_pi = 2.0 * std::numbers::pi;
  const double swing = duration - lift_off;
  const double u = (t - lift_off) / swing;
  const Eigen::Vector3d p = smooth_step(u);
  const double dz = target.z() - start.z(), turn = yaw_difference(target_yaw, start_yaw);
  Eigen::Matrix<double, 2, 3> q;
  q.row(0) << start.z() + dz * p(0) + 0.5 * height * (1.0 - std::cos(two_pi * u)),
      (dz * p(1) + height * std::numbers::pi * std::sin(two_pi * u)) / swing,
      (dz * p(2) + height * std::numbers::pi * two_pi * std::cos(two_pi * u)) / (swing * swing);
  q.row(1) << start_yaw + turn * p(0), turn * p(1) / swing, turn * p(2) / (swing * swing);
  return q;
}

Eigen::Vector3d SwingMotion::position(double t) const {
  if (!active || t <= lift_off) return start;
  if (t >= lands_at()) return target;
  Eigen::Vector3d p;
  p.head<2>() = horizontal(t).col(0);
  if (retimed && t >= retime_time) {
    p.z() = height_and_yaw(t)(0, 0);
    return p;
  }
  const double u = (t - lift_off) / (duration - lift_off);
  p.z() = start.z() + (target.z() - start.z()) * smooth_step(u)(0) +
          0.5 * height * (1.0 - std::cos(2.0 * std::numbers::pi * u));
  return p;
}

double SwingMotion::yaw(double t) const {
  if (!active || t <= lift_off) return start_yaw;
  if (t >= lands_at()) return target_yaw;
  if (retimed && t >= retime_time) return height_and_yaw(t)(1, 0);
  const double u = (t - lift_off) / (duration - lift_off);
  return start_yaw + yaw_difference(target_yaw, start_yaw) * smooth_step(u)(0);
}

Eigen::Vector3d SwingMotion::velocity(double t) const {
  const double swing = duration - lift_off;
  if (!active || !(swing > 0.0) || t < lift_off || t > lands_at()) return Eigen::Vector3d::Zero();
  Eigen::Vector3d v;
  v.head<2>() = horizontal(t).col(1);
  if (retimed && t >= retime_time) {
    v.z() = height_and_yaw(t)(0, 1);
    return v;
  }
  const double u = (t - lift_off) / swing;
  const double rate = smooth_step(u)(1) / swing;  // d/dt of u - sin(2 pi u) / (2 pi)
  v.z() = (target.z() - start.z()) * rate + height * std::numbers::pi * std::sin(2.0 * std::numbers::pi * u) / swing;
  return v;
}

void SwingMotion::retarget(double t, const Eigen::Vector2d& landing) { retarget(t, landing, lands_at()); }

void SwingMotion::retarget(double t, const Eigen::Vector2d& landing, double new_touchdown) {
  if (!active || !(t < lands_at())) return;
  if (t <= lift_off) {  // still standing: the profile as planned, to the new landing
    target.head<2>() = landing;
    return;
  }
  const Eigen::Matrix<double, 2, 3> now = horizontal(t);  // the path in force, before the touchdown moves
  if (new_touchdown != lands_at() && new_touchdown > t && new_touchdown <= duration) {
    const Eigen::Matrix<double, 2, 3> vertical = height_and_yaw(t);
    const Eigen::Vector2d rest(target.z(), vertical(1, 0) + yaw_difference(target_yaw, vertical(1, 0)));
    retime_path = quintic_to_rest<2>(vertical, rest, new_touchdown - t);
    retime_time = t;
    touchdown = new_touchdown;
    retimed = true;
  }
  retarget_path = quintic_to_rest<2>(now, landing, lands_at() - t);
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

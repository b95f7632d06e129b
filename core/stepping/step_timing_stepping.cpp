#include "core/stepping/step_timing_stepping.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>

#include <Eigen/Dense>
#include <fmt/format.h>

#include "core/planning/step_targets.hpp"
#include "core/stepping/capture_point_stepping.hpp"
#include "core/stepping/step_limits.hpp"

namespace pedilab {

namespace {

// min 1/2 z'Hz + c'z over lower <= z <= upper, H positive definite: the least cost over every
// face's own minimiser that lies in the box (the optimum is one of them).
Eigen::Vector3d box_qp(const Eigen::Matrix3d& H, const Eigen::Vector3d& c, const Eigen::Vector3d& lower,
                       const Eigen::Vector3d& upper) {
  Eigen::Vector3d best = Eigen::Vector3d::Zero();
  double best_cost = std::numeric_limits<double>::infinity();
  for (int code = 0; code < 27; ++code) {
    Eigen::Matrix3d A = H;
    Eigen::Vector3d b = -c;
    int rest = code;
    for (int i = 0; i < 3; ++i, rest /= 3) {
      const int state = rest % 3;  // 0 free, 1 at its lower bound, 2 at its upper
      if (state == 0) continue;
      A.row(i).setZero();
      A(i, i) = 1.0;
      b(i) = state == 1 ? lower(i) : upper(i);
    }
    const Eigen::Vector3d z = A.partialPivLu().solve(b);
    if (!z.allFinite() || (z.array() < lower.array() - 1e-12).any() || (z.array() > upper.array() + 1e-12).any()) continue;
    const double cost = 0.5 * z.dot(H * z) + c.dot(z);
    if (cost < best_cost) {
      best_cost = cost;
      best = z.cwiseMax(lower).cwiseMin(upper);
    }
  }
  return best;
}

}  // namespace

OptionsSchema<StepTimingOptions> step_timing_options_schema() {
  OptionsSchema<StepTimingOptions> schema;
  schema.real("step_weight", &StepTimingOptions::step_weight,
              {.lower = 0.0, .upper = 1e4, .unit = "1/m^2", .doc = "weight of the landing's move", .log_scale = true})
      .real("time_weight", &StepTimingOptions::time_weight,
            {.lower = 0.0, .upper = 1e2, .doc = "weight of kappa = e^(omega dT)'s change (dT: the step's lengthening)",
             .log_scale = true})
      .real("offset_weight", &StepTimingOptions::offset_weight,
            {.lower = 0.0, .upper = 1e6, .lower_open = true, .unit = "1/m^2",
             .doc = "weight of the touchdown DCM offset's change", .log_scale = true})
      .real("min_duration_share", &StepTimingOptions::min_duration_share,
            {.lower = 0.2, .upper = 1.0, .doc = "the shortest step, a share of the commanded T"})
      .real("max_duration_share", &StepTimingOptions::max_duration_share,
            {.lower = 1.0, .upper = 3.0, .doc = "the longest step, a share of the commanded T"})
      .real("ankle_share", &StepTimingOptions::ankle_share,
            {.lower = 0.0, .upper = 1.0,
             .doc = "share of the stance sole's half-length and half-width the ZMP may move to absorb the DCM "
                    "offset before the step does (0: the paper's, the CoP held at the sole's centre)"})
      .flag("in_swing", &StepTimingOptions::in_swing,
            "also solve at every control tick of the step in flight (the paper's every control cycle): the "
            "landing moved and the touchdown brought forward while the foot is in the air");
  return add_step_limit_options(schema);
}

StepTimingStepping::StepTimingStepping(const SteppingSettings& settings, const StepTimingOptions& options)
    : SteppingLayer(settings), options_(options) {
  if (!(options_.step_weight + options_.time_weight > 0.0)) {
    throw std::invalid_argument("step_weight, time_weight: at least one must be > 0 (else the step is undetermined)");
  }
}

double StepTimingStepping::longest_duration(const StepCommand& commanded) const {
  return options_.max_duration_share * commanded.T;
}

void StepTimingStepping::move(const SteppingInput& in, StepCommand& out, SteppingSignals& signals) const {
  const SteppingSettings& s = settings();
  const double height = std::max(in.nominal.position.z() - s.ground_height, 1e-3);
  const double omega = std::sqrt(s.gravity / height);
  const Eigen::Vector2d measured = capture_point(in.measured, omega), nominal = capture_point(in.nominal, omega);
  signals.capture_point_offset = measured - nominal;
  const StepLimits limits = step_limits(s, in, height, options_.min_gap, options_.reach_share);
  if (!limits.can_step()) {  // the legs cannot step at this height: the commanded step stands
    signals.clipped = true;
    return;
  }
  // The nominal touchdown DCM: the command's goal from the state the plan expected here.
  PlannerState expected;
  expected.com = in.nominal;
  expected.feet = in.feet;
  Eigen::Vector2d goal_dcm;
  for (int a = 0; a < 2; ++a) {
    const BoundaryValues goal = desired_boundary(in.commanded, expected, a);
    goal_dcm(a) = goal.com_end + goal.velocity_end / omega;
  }
  // In the step frame about the stance sole u0: the grown offset r = delta e^{omega T_n}, the lever
  // G = xi_n(T_n) + r - u0, the commanded landing; then b - b_n = r + G s - e.
  const Eigen::Rotation2Dd frame(limits.yaw);
  // The time left to the touchdown the boundary chose: T at the boundary, less in the swing.
  const double growth = std::exp(omega * std::max(in.commanded.T - in.elapsed, 0.0));
  // A ZMP moved by d for the step's whole duration moves the touchdown DCM by d (growth - 1)
  // against the offset: the replanning planner and the stabiliser do that within the sole, so the
  // step answers only what that room leaves (per axis of the step frame).
  const Eigen::Vector2d room = options_.ankle_share * 0.5 * Eigen::Vector2d(s.sole.length, s.sole.width);
  const Eigen::Vector2d grown = frame.inverse() * (growth * signals.capture_point_offset);
  const Eigen::Vector2d absorbed = (growth - 1.0) * room;
  const Eigen::Vector2d r = grown.cwiseSign().cwiseProduct((grown.cwiseAbs() - absorbed).cwiseMax(0.0));
  const Eigen::Vector2d lever = frame.inverse() * (goal_dcm - limits.stance) + r;
  const Eigen::Vector2d landing = frame.inverse() * (in.commanded.target.head<2>() - limits.stance);
  const double wu = options_.step_weight, wt = options_.time_weight, wb = options_.offset_weight;
  Eigen::Matrix3d H = Eigen::Matrix3d::Zero();
  H.topLeftCorner<2, 2>().diagonal().setConstant(2.0 * (wu + wb));
  H.block<2, 1>(0, 2) = -2.0 * wb * lever;
  H.block<1, 2>(2, 0) = -2.0 * wb * lever.transpose();
  H(2, 2) = 2.0 * (wt + wb * lever.squaredNorm());
  Eigen::Vector3d c;
  c << -2.0 * wb * r, 2.0 * wb * r.dot(lever);
  // Bounds: forward within the reach at the least width, lateral in [min width, reach] outward.
  const double forward = std::sqrt(std::max(limits.reach * limits.reach - limits.min_width * limits.min_width, 0.0));
  const double lateral_low = limits.outward > 0.0 ? limits.min_width : -limits.reach;
  const double lateral_high = limits.outward > 0.0 ? limits.reach : -limits.min_width;
  const double T = in.commanded.T;
  // kappa's bounds, as the duration's change: the shares of T; in flight not past T (the
  // interval's COM plan ends there; the drive keeps the touchdown after the tick).
  const double shortest = options_.min_duration_share * T;
  const double longest = in.elapsed > 0.0 ? T : options_.max_duration_share * T;
  const double sooner = (options_.min_duration_share - 1.0) * T;
  const double later = in.elapsed > 0.0 ? 0.0 : (options_.max_duration_share - 1.0) * T;
  const Eigen::Vector3d lower(-forward - landing.x(), lateral_low - landing.y(), std::exp(omega * sooner) - 1.0);
  const Eigen::Vector3d upper(forward - landing.x(), lateral_high - landing.y(), std::exp(omega * later) - 1.0);
  const Eigen::Vector3d z = box_qp(H, c, lower.cwiseMin(0.0), upper.cwiseMax(0.0));
  // On the plan the QP's answer is zero: a command within the limits stands to the bit. One that
  // is not (the stance foot moved by an earlier step) is clipped, moved or not.
  Eigen::Vector2d target = in.commanded.target.head<2>();
  if (z.head<2>() != Eigen::Vector2d::Zero()) target += frame * z.head<2>();
  const bool clipped = clip_step(limits, target);
  out.target.head<2>() = target;
  signals.clipped = clipped || (z.head<2>().array() <= lower.head<2>().array() + 1e-12).any() ||
                    (z.head<2>().array() >= upper.head<2>().array() - 1e-12).any();
  if (z(2) != 0.0) out.T = std::clamp(T + std::log1p(z(2)) / omega, shortest, longest);
}

}  // namespace pedilab

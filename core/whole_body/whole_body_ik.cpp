// Damped least-squares whole-body IK: residuals, the stacked Jacobian, the step and joint limits.
#include "core/whole_body/whole_body_ik.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include <Eigen/Geometry>
#include <fmt/format.h>

namespace pedilab {

namespace {

// Target times closer than this are the same instant [s] (far below any control period).
constexpr double kSameInstant = 1e-9;

// The identity orientation target (a level sole, an upright trunk) is every planner's: the
// residuals skip its products, so those solves are the same to the bit as with no target.
bool is_identity(const Eigen::Quaterniond& q) { return q.w() == 1.0 && q.vec().isZero(0.0); }

// Rotation vector taking `current` to `target`, world frame.
Eigen::Vector3d orientation_error(const Eigen::Matrix3d& current, const Eigen::Quaterniond& target) {
  const Eigen::AngleAxisd aa(is_identity(target) ? Eigen::Matrix3d(current.transpose())
                                                 : Eigen::Matrix3d(target.toRotationMatrix() * current.transpose()));
  return aa.angle() * aa.axis();
}

void check_finite(const Eigen::Ref<const Eigen::VectorXd>& v, const char* field, double t) {
  if (!v.allFinite()) throw std::invalid_argument(fmt::format("t = {} s: whole-body target {} is not finite", t, field));
}

// First row of a task in the stacked error and Jacobian (IkTask order, three rows each).
constexpr int row_of(IkTask task) { return 3 * static_cast<int>(task); }

constexpr IkTask position_task(StepFoot foot) {
  return foot == StepFoot::Left ? IkTask::LeftFootPosition : IkTask::RightFootPosition;
}
constexpr IkTask orientation_task(StepFoot foot) {
  return foot == StepFoot::Left ? IkTask::LeftFootOrientation : IkTask::RightFootOrientation;
}

bool is_orientation(IkTask task) {
  return task == IkTask::LeftFootOrientation || task == IkTask::RightFootOrientation ||
         task == IkTask::TrunkOrientation;
}

}  // namespace

IkWorkspace::IkWorkspace(std::shared_ptr<const RobotModel> model)
    : data_(model),
      q_(model->nominal_configuration()),
      q_last_(model->nq()),
      q_previous_(model->nq()),
      q_before_(model->nq()),
      com_jacobian_(3, model->nv()),
      linear_(3, model->nv()),
      angular_(3, model->nv()),
      step_(Eigen::VectorXd::Zero(model->nv())),
      rate_(Eigen::VectorXd::Zero(model->nv())) {
  const auto joints = model->joints();
  const auto moving = std::count_if(joints.begin(), joints.end(), [](const RobotJoint& j) { return !j.held; });
  const auto n = 6 + static_cast<Eigen::Index>(moving);
  jacobian_.resize(kIkRows, n);
  q_start_.resize(model->nq());
  free_jacobian_.resize(kIkRows, n);
  active_step_.resize(n);
  column_free_.assign(static_cast<std::size_t>(n), 1);
}

WholeBodyIk::WholeBodyIk(std::shared_ptr<const RobotModel> model, IkSettings settings)
    : model_(std::move(model)), settings_(settings) {
  if (!(settings_.position_tolerance > 0.0) || !(settings_.orientation_tolerance > 0.0) ||
      !(settings_.polish_tolerance > 0.0) || settings_.max_iterations < 1 || !(settings_.damping_bias > 0.0)) {
    throw std::invalid_argument("IK settings: tolerances, damping bias and max_iterations must be positive");
  }
  for (int k = 0; k < 6; ++k) active_dofs_.push_back(model_->base_dof() + k);
  const auto joints = model_->joints();
  for (std::size_t i = 0; i < joints.size(); ++i) {
    if (joints[i].held) continue;
    if (joints[i].limited) {
      limited_joints_.push_back(static_cast<int>(i));
      limited_columns_.push_back(static_cast<int>(active_dofs_.size()));
    }
    active_dofs_.push_back(joints[i].dof);
  }
  trunk_yield_ = model_->settings().trunk_yield;
}

double WholeBodyIk::tolerance(IkTask task) const {
  return is_orientation(task) ? settings_.orientation_tolerance : settings_.position_tolerance;
}

double WholeBodyIk::tolerance(IkTask task, bool trunk_yielded) const {
  return trunk_yielded && task == IkTask::TrunkOrientation ? trunk_yield_ : tolerance(task);
}

void WholeBodyIk::reset(IkWorkspace& ws) const {
  ws.q_ = model_->nominal_configuration();
  ws.warm_ = false;
  ws.has_previous_ = false;
  ws.has_before_ = false;
  ws.trunk_yield_max_ = 0.0;
  ws.trunk_yielded_solves_ = 0;
}

void WholeBodyIk::predict(double t, IkWorkspace& ws) const {
  const double span = ws.t_ - ws.t_previous_;
  const double ahead = t - ws.t_;
  if (!ws.has_previous_ || !ws.converged_ || !(span > kSameInstant) || !(ahead > kSameInstant) || ahead > 2.0 * span) {
    return;
  }
  const mjModel* m = model_->mj();
  // Newton's form from the newest solution q2: q(t) = q2 + (t - t2) [q1, q2] + (t - t2)(t - t1)
  // [q0, q1, q2], divided differences in the tangent space (the step buffer holds the motion
  // here; it is overwritten by the first iteration).
  mj_differentiatePos(m, ws.step_.data(), span, ws.q_previous_.data(), ws.q_last_.data());
  const double back = ws.t_previous_ - ws.t_before_;
  if (ws.has_before_ && back > kSameInstant) {
    mj_differentiatePos(m, ws.rate_.data(), back, ws.q_before_.data(), ws.q_previous_.data());
    ws.rate_ = (ws.step_ - ws.rate_) / (span + back);
    ws.step_ = ahead * ws.step_ + (ahead * (ahead + span)) * ws.rate_;
  } else {
    ws.step_ *= ahead;
  }
  mj_integratePos(m, ws.q_.data(), ws.step_.data(), 1.0);
  clamp_to_limits(ws.q_);
}

void WholeBodyIk::evaluate_residuals(const WholeBodyTarget& target, IkWorkspace& ws, IkResult& result) const {
  RobotData& d = ws.data_;
  d.qpos() = ws.q_;
  d.update_kinematics();
  ws.error_.segment<3>(row_of(IkTask::Com)) = target.com - d.com();
  for (StepFoot foot : {StepFoot::Left, StepFoot::Right}) {
    const int body = model_->foot_body(foot);
    // The foot frame's origin sits at the sole centre minus the (foot-frame) sole offset, rotated
    // into the world by the sole's target orientation (identity for a level sole).
    const Eigen::Quaterniond& orientation = target.orientation_of(foot);
    const Eigen::Vector3d offset = model_->sole_centre_in_foot(foot);
    const Eigen::Vector3d origin_target =
        target.feet.of(foot) - (is_identity(orientation) ? offset : Eigen::Vector3d(orientation * offset));
    ws.error_.segment<3>(row_of(position_task(foot))) = origin_target - d.body_position(body);
    ws.error_.segment<3>(row_of(orientation_task(foot))) = orientation_error(d.body_rotation(body), orientation);
  }
  ws.error_.segment<3>(row_of(IkTask::TrunkOrientation)) =
      orientation_error(d.body_rotation(model_->trunk_body()), target.trunk_orientation);

  double worst_ratio = -1.0;
  result.largest_residual = 0.0;
  for (int k = 0; k < kIkTaskCount; ++k) {
    const auto task = static_cast<IkTask>(k);
    const double r = ws.error_.segment<3>(row_of(task)).norm();
    result.residuals[static_cast<std::size_t>(k)] = r;
    result.largest_residual = std::isfinite(r) ? std::max(result.largest_residual, r) : HUGE_VAL;
    const double ratio = std::isfinite(r) ? r / tolerance(task, result.trunk_yielded) : HUGE_VAL;
    if (ratio > worst_ratio) {
      worst_ratio = ratio;
      result.worst = task;
    }
  }
  result.converged = worst_ratio <= 1.0;
}

void WholeBodyIk::build_jacobian(IkWorkspace& ws) const {
  const mjModel* m = model_->mj();
  const mjData* d = ws.data_.mj();
  ws.data_.com_jacobian(ws.com_jacobian_);
  const auto put = [&](int row, const RobotData::Jacobian3& source) {
    for (std::size_t c = 0; c < active_dofs_.size(); ++c) {
      ws.jacobian_.block<3, 1>(row, static_cast<Eigen::Index>(c)) = source.col(active_dofs_[c]);
    }
  };
  put(row_of(IkTask::Com), ws.com_jacobian_);
  for (StepFoot foot : {StepFoot::Left, StepFoot::Right}) {
    mj_jacBody(m, d, ws.linear_.data(), ws.angular_.data(), model_->foot_body(foot));
    put(row_of(position_task(foot)), ws.linear_);
    put(row_of(orientation_task(foot)), ws.angular_);
  }
  mj_jacBody(m, d, nullptr, ws.angular_.data(), model_->trunk_body());
  put(row_of(IkTask::TrunkOrientation), ws.angular_);
}

void WholeBodyIk::clamp_to_limits(Eigen::VectorXd& q) const {
  const auto joints = model_->joints();
  for (int i : limited_joints_) {
    const RobotJoint& j = joints[static_cast<std::size_t>(i)];
    q(j.qpos) = std::clamp(q(j.qpos), j.range.lower, j.range.upper);
  }
}

IkResult WholeBodyIk::solve(const WholeBodyTarget& target, IkWorkspace& ws) const {
  if (!std::isfinite(target.t)) throw std::invalid_argument("whole-body target t is not finite");
  check_finite(target.com, "com", target.t);
  check_finite(target.feet.left, "feet.left", target.t);
  check_finite(target.feet.right, "feet.right", target.t);
  check_finite(target.left_orientation.coeffs(), "left_orientation", target.t);
  check_finite(target.right_orientation.coeffs(), "right_orientation", target.t);
  check_finite(target.trunk_orientation.coeffs(), "trunk_orientation", target.t);
  if (ws.jacobian_.cols() != static_cast<Eigen::Index>(active_dofs_.size()) || ws.q_.size() != model_->nq()) {
    throw std::logic_error("IK workspace made for another robot model");
  }
  const bool warm = ws.warm_;
  if (warm) {
    ws.q_last_ = ws.q_;
    predict(target.t, ws);
  } else {
    // Cold start: the nominal posture, shifted so that its COM is the target's.
    ws.q_ = model_->nominal_configuration();
    ws.data_.qpos() = ws.q_;
    ws.data_.update_kinematics();
    ws.q_.segment<3>(model_->base_qpos()) += target.com - ws.data_.com();
    ws.warm_ = true;
  }
  // A second target at the same instant (the other one-sided limit at a seam) keeps the history,
  // so that the next step is still predicted from two distinct times.
  // Times a rounding error apart are one instant: 700 x 1 ms is 0.7000000000000001 s, not the
  // 0.7 s an interval of 0.7 s ends at, and differencing a seam's jump over 1e-16 s diverges.
  const bool same_instant = warm && std::abs(target.t - ws.t_) <= kSameInstant;
  ws.q_start_ = ws.q_;
  IkResult result = iterate(target, ws);
  if (!result.converged && trunk_yield_ > 0.0) {
    ws.q_ = ws.q_start_;
    result = iterate_trunk_yielding(target, ws);
    if (result.converged) {
      ws.trunk_yield_max_ = std::max(ws.trunk_yield_max_, result.residuals[static_cast<std::size_t>(IkTask::TrunkOrientation)]);
      ++ws.trunk_yielded_solves_;
    }
  }
  // The predictor's history: the last three solutions, as long as they converged.
  if (!same_instant) {
    ws.has_before_ = ws.has_previous_ && warm && ws.converged_;
    if (ws.has_before_) {
      ws.q_before_.swap(ws.q_previous_);
      ws.t_before_ = ws.t_previous_;
    }
    ws.has_previous_ = warm && ws.converged_;
    if (ws.has_previous_) {
      ws.q_previous_.swap(ws.q_last_);
      ws.t_previous_ = ws.t_;
    }
  }
  ws.t_ = target.t;
  ws.converged_ = result.converged;
  return result;
}

IkResult WholeBodyIk::iterate(const WholeBodyTarget& target, IkWorkspace& ws) const {
  IkResult result;
  const mjModel* m = model_->mj();
  double previous_largest = HUGE_VAL;
  while (true) {
    evaluate_residuals(target, ws, result);
    const bool stalled = result.largest_residual > 0.5 * previous_largest;
    const bool polished = result.largest_residual <= settings_.polish_tolerance || stalled;  // at the rounding floor or a limit
    if ((result.converged && polished) || result.iterations >= settings_.max_iterations) return result;
    // A robot whose trunk may yield hands a stalled solve to the yielding one at once.
    constexpr int kStallIterations = 3;
    if (trunk_yield_ > 0.0 && stalled && result.iterations >= kStallIterations) return result;
    previous_largest = result.largest_residual;
    build_jacobian(ws);
    // dq = J^T (J J^T + lambda I)^-1 e: the singularity-robust inverse of eq. (34).
    const double lambda = ws.error_.squaredNorm() + settings_.damping_bias;
    ws.normal_.noalias() = ws.jacobian_.lazyProduct(ws.jacobian_.transpose());
    ws.normal_.diagonal().array() += lambda;
    ws.llt_.compute(ws.normal_);
    ws.multiplier_ = ws.llt_.solve(ws.error_);
    ws.step_.setZero();
    for (std::size_t c = 0; c < active_dofs_.size(); ++c) {
      ws.step_(active_dofs_[c]) = ws.jacobian_.col(static_cast<Eigen::Index>(c)).dot(ws.multiplier_);
    }
    if (!ws.step_.allFinite()) return result;  // keeps the last finite posture; reported as not converged
    mj_integratePos(m, ws.q_.data(), ws.step_.data(), 1.0);
    clamp_to_limits(ws.q_);
    ++result.iterations;
  }
}

IkResult WholeBodyIk::iterate_trunk_yielding(const WholeBodyTarget& target, IkWorkspace& ws) const {
  IkResult result;
  result.trunk_yielded = true;
  const mjModel* m = model_->mj();
  while (true) {
    evaluate_residuals(target, ws, result);
    if (result.iterations >= settings_.max_iterations) return result;
    build_jacobian(ws);
    trunk_yielding_step(ws);
    if (!ws.step_.allFinite()) return result;  // keeps the last finite posture; reported as not converged
    // Converged where the step vanishes: the trunk's residual need not (that is the yield).
    if (result.converged && ws.step_.lpNorm<Eigen::Infinity>() <= settings_.polish_tolerance) return result;
    mj_integratePos(m, ws.q_.data(), ws.step_.data(), 1.0);
    clamp_to_limits(ws.q_);
    ++result.iterations;
  }
}

void WholeBodyIk::trunk_yielding_step(IkWorkspace& ws) const {
  static_assert(row_of(IkTask::TrunkOrientation) == kIkRows - 3, "the trunk's three rows come last");
  const auto joints = model_->joints();
  const auto n = ws.jacobian_.cols();
  std::fill(ws.column_free_.begin(), ws.column_free_.end(), 1);
  constexpr double kTrunkWeight = 0.01;
  // A joint at a limit that the step would push beyond leaves the Jacobian: the other joints
  // then do its share (clamping it would discard that part of the step). Each pass removes at
  // least one column or ends the loop; six passes cover a leg's joints.
  constexpr int kPasses = 6;
  for (int pass = 0; pass < kPasses; ++pass) {
    ws.free_jacobian_ = ws.jacobian_;
    for (Eigen::Index c = 0; c < n; ++c) {
      if (!ws.column_free_[static_cast<std::size_t>(c)]) ws.free_jacobian_.col(c).setZero();
    }
    // The trunk's rows weighted down: the least-squares step leaves what cannot be met to the
    // trunk (the legs keep about kTrunkWeight^2 of it).
    ws.free_jacobian_.bottomRows<3>() *= kTrunkWeight;
    Eigen::Matrix<double, kIkRows, 1> weighted = ws.error_;
    weighted.tail<3>() *= kTrunkWeight;
    ws.normal_.noalias() = ws.free_jacobian_ * ws.free_jacobian_.transpose();
    ws.normal_.diagonal().array() += weighted.squaredNorm() + settings_.damping_bias;
    ws.llt_.compute(ws.normal_);
    ws.multiplier_ = ws.llt_.solve(weighted);
    ws.active_step_.noalias() = ws.free_jacobian_.transpose() * ws.multiplier_;

    bool removed = false;
    for (std::size_t l = 0; l < limited_joints_.size(); ++l) {
      const auto c = static_cast<std::size_t>(limited_columns_[l]);
      if (!ws.column_free_[c]) continue;
      const RobotJoint& j = joints[static_cast<std::size_t>(limited_joints_[l])];
      const double q = ws.q_(j.qpos);
      const double dq = ws.active_step_(static_cast<Eigen::Index>(c));
      if ((q <= j.range.lower && dq < 0.0) || (q >= j.range.upper && dq > 0.0)) {
        ws.column_free_[c] = 0;
        removed = true;
      }
    }
    if (!removed) break;
  }
  ws.step_.setZero();
  for (std::size_t c = 0; c < active_dofs_.size(); ++c) ws.step_(active_dofs_[c]) = ws.active_step_(static_cast<Eigen::Index>(c));
}

std::string WholeBodyIk::task_name(IkTask task, const WholeBodyTarget& target) const {
  const auto foot_name = [&](StepFoot foot) {
    const char* role = target.phase == SupportPhase::Single && foot != target.support ? "swing" : "support";
    return fmt::format("{} foot ({})", role, model_->settings().foot(foot).body);
  };
  switch (task) {
    case IkTask::Com: return "COM position";
    case IkTask::LeftFootPosition: return foot_name(StepFoot::Left) + " position";
    case IkTask::LeftFootOrientation: return foot_name(StepFoot::Left) + " orientation";
    case IkTask::RightFootPosition: return foot_name(StepFoot::Right) + " position";
    case IkTask::RightFootOrientation: return foot_name(StepFoot::Right) + " orientation";
    case IkTask::TrunkOrientation: return fmt::format("trunk ({}) orientation", model_->settings().trunk);
  }
  return "?";
}

std::string WholeBodyIk::describe_failure(const IkResult& result, const WholeBodyTarget& target) const {
  const double scale = 1e3;
  const char* unit = is_orientation(result.worst) ? "mrad" : "mm";
  return fmt::format("t = {:.4f} s: IK did not reach the {}: residual {:.4g} {} > {:.4g} {} after {} iterations",
                     target.t, task_name(result.worst, target), result.worst_residual() * scale, unit,
                     tolerance(result.worst, result.trunk_yielded) * scale, unit, result.iterations);
}

}  // namespace pedilab

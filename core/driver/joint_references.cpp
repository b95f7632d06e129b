// IK one step ahead and the finite-difference velocity references of an interval.
#include "core/driver/joint_references.hpp"

namespace pedilab {

JointReferences::JointReferences(const WholeBodyIk& ik, IkWorkspace& workspace, double control_period)
    : ik_(ik), workspace_(workspace), dt_(control_period) {
  const auto n = static_cast<Eigen::Index>(ik.model().joints().size());
  for (Eigen::VectorXd* v : {&previous_, &current_, &next_, &position_, &velocity_}) v->setZero(n);
}

bool JointReferences::solve(double local_t, Eigen::VectorXd& joints, WholeBodyTarget& target) {
  target = plan_target(*plan_, local_t, start_time_ + local_t, pivot_);
  const IkResult r = ik_.solve(target, workspace_);
  if (!r.converged) {
    failure_ = r;
    failed_target_ = target;
    return false;
  }
  const auto model_joints = ik_.model().joints();
  const Eigen::VectorXd& q = workspace_.configuration();
  for (std::size_t j = 0; j < model_joints.size(); ++j) joints(static_cast<Eigen::Index>(j)) = q(model_joints[j].qpos);
  return true;
}

bool JointReferences::begin(const IntervalPlan& plan, double start_time, StepFoot pivot, int steps) {
  plan_ = &plan;
  start_time_ = start_time;
  pivot_ = pivot;
  steps_ = steps;
  step_ = 0;
  if (!solve(0.0, current_, current_target_) || !solve(step_ == steps_ - 1 ? plan.T : dt_, next_, next_target_)) {
    return false;
  }
  update_velocity();
  return true;
}

bool JointReferences::advance() {
  ++step_;
  previous_.swap(current_);
  current_.swap(next_);
  current_target_ = next_target_;
  const double local = step_ + 1 >= steps_ ? plan_->T : (step_ + 1) * dt_;
  if (!solve(local, next_, next_target_)) return false;
  update_velocity();
  return true;
}

bool JointReferences::refresh() {
  const double local = step_ + 1 >= steps_ ? plan_->T : (step_ + 1) * dt_;
  if (!solve(local, next_, next_target_)) return false;
  update_velocity();
  return true;
}

void JointReferences::update_velocity() {
  position_ = current_;
  if (step_ == 0) {
    velocity_ = (next_ - current_) / dt_;
  } else {
    velocity_ = (next_ - previous_) / (2.0 * dt_);
  }
}

}  // namespace pedilab

#include "core/driver/stabilised_references.hpp"

namespace pedilab {

StabilisedReferences::StabilisedReferences(const WholeBodyIk& ik, IkWorkspace& workspace, double control_period)
    : ik_(ik), workspace_(workspace), dt_(control_period) {
  const auto n = static_cast<Eigen::Index>(ik.model().joints().size());
  for (Eigen::VectorXd* v : {&current_, &next_, &position_, &velocity_}) v->setZero(n);
}

void StabilisedReferences::read_joints(Eigen::VectorXd& joints) const {
  const auto model_joints = ik_.model().joints();
  const Eigen::VectorXd& q = workspace_.configuration();
  for (std::size_t j = 0; j < model_joints.size(); ++j) joints(static_cast<Eigen::Index>(j)) = q(model_joints[j].qpos);
}

void StabilisedReferences::start() {
  near_misses_ = 0;
  read_joints(current_);
  position_ = current_;
  velocity_.setZero();
}

bool StabilisedReferences::advance(const WholeBodyTarget& target) {
  const IkResult r = ik_.solve(target, workspace_);
  if (!r.converged) {
    constexpr double kCommandedShare = 10.0;  // of the IK's tolerance (see the header)
    bool close = true;
    for (int k = 0; k < kIkTaskCount; ++k) {
      close = close && r.residuals[static_cast<std::size_t>(k)] <= kCommandedShare * ik_.tolerance(static_cast<IkTask>(k));
    }
    if (!close) {
      failure_ = r;
      failed_target_ = target;
      return false;
    }
    ++near_misses_;
  }
  read_joints(next_);
  position_ = current_;
  velocity_ = (next_ - current_) / dt_;
  current_.swap(next_);
  return true;
}

}  // namespace pedilab

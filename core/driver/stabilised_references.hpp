#pragma once
// Joint references of a closed-loop drive: each control tick the stabiliser's corrected target for
// the end of the tick goes through the whole-body IK (warm-started from the last tick's solution:
// one retargeted solve per tick, as the open-loop JointReferences), and the servos get the last
// posture with the velocity that reaches the new one in one control period. No allocation per tick.
//
// A corrected target the IK reaches only to within ten times its tolerances (1 mm, 1 mrad with the
// defaults) is still commanded, and counted (near_misses()): a stabiliser's correction is feedback,
// tracked by servos whose own error is larger, and near a joint limit (MuJoCo's humanoid has 5 deg
// of outward hip roll) the IK stalls a hair short of a tilted sole. Beyond that it is an IK failure,
// as for the plan's own targets.

#include <Eigen/Core>

#include "core/whole_body/whole_body_ik.hpp"
#include "core/whole_body/whole_body_target.hpp"

namespace pedilab {

class StabilisedReferences {
 public:
  StabilisedReferences(const WholeBodyIk& ik, IkWorkspace& workspace, double control_period);

  // From the posture the IK workspace holds now (the robot's last commanded one), at rest.
  void start();
  // Solves `target` (the end of the coming tick). False on an IK failure (see failure()).
  bool advance(const WholeBodyTarget& target);

  const Eigen::VectorXd& position() const { return position_; }  // model().joints() order
  const Eigen::VectorXd& velocity() const { return velocity_; }
  const Eigen::VectorXd& configuration() const { return workspace_.configuration(); }
  const IkResult& failure() const { return failure_; }
  const WholeBodyTarget& failed_target() const { return failed_target_; }
  int near_misses() const { return near_misses_; }  // since start()

 private:
  void read_joints(Eigen::VectorXd& joints) const;

  const WholeBodyIk& ik_;
  IkWorkspace& workspace_;
  double dt_;
  Eigen::VectorXd current_, next_, position_, velocity_;
  IkResult failure_;
  WholeBodyTarget failed_target_;
  int near_misses_ = 0;
};

}  // namespace pedilab

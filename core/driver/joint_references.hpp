#pragma once
// Joint references of a planned interval at the control rate: the whole-body IK (warm-started
// step to step) one control step ahead, so that the velocity reference is the central difference
// of the neighbouring postures inside the interval (one-sided at its ends, where the plan of the
// next interval may start from another state). No allocation per step.

#include <Eigen/Core>

#include "core/planning/interval_plan.hpp"
#include "core/whole_body/whole_body_ik.hpp"
#include "core/whole_body/whole_body_target.hpp"

namespace pedilab {

// plan_target and interval_pivot (core/whole_body/whole_body_target.hpp) give the targets.

class JointReferences {
 public:
  JointReferences(const WholeBodyIk& ik, IkWorkspace& workspace, double control_period);

  // Starts the interval at global time `start_time`, executed in `steps` control periods (the
  // last one ending at local time T). False if the IK does not reach a posture (see failure()).
  bool begin(const IntervalPlan& plan, double start_time, StepFoot pivot, int steps);
  // Moves to the next control step. False on an IK failure.
  bool advance();
  // Re-solves the next step's posture from the plan as it is now (after a replan spliced its
  // rest), so the velocity reference leads to it. False on an IK failure.
  bool refresh();

  // References for the current step (model().joints() order).
  const Eigen::VectorXd& position() const { return position_; }
  const Eigen::VectorXd& velocity() const { return velocity_; }
  // The plan at the end of the current step.
  const WholeBodyTarget& step_end_target() const { return next_target_; }
  // The last IK posture solved (qpos: base pose, joints).
  const Eigen::VectorXd& configuration() const { return workspace_.configuration(); }
  // The failed solve, with its message.
  const IkResult& failure() const { return failure_; }
  const WholeBodyTarget& failed_target() const { return failed_target_; }

 private:
  bool solve(double local_t, Eigen::VectorXd& joints, WholeBodyTarget& target);
  void update_velocity();

  const WholeBodyIk& ik_;
  IkWorkspace& workspace_;
  double dt_;
  const IntervalPlan* plan_ = nullptr;
  double start_time_ = 0.0;
  StepFoot pivot_ = StepFoot::Left;
  int steps_ = 0;
  int step_ = 0;
  Eigen::VectorXd previous_, current_, next_;  // joint postures at steps k-1, k, k+1
  Eigen::VectorXd position_, velocity_;
  WholeBodyTarget current_target_, next_target_;
  IkResult failure_;
  WholeBodyTarget failed_target_;
};

}  // namespace pedilab

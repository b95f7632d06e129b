#pragma once
// The whole-body check of a planned motion, whichever planner made it: IK over the whole series
// (warm-started sample to sample), finite-difference velocities and accelerations within each
// smooth stretch, the inverse-dynamics checker on every sample, and the run's metrics.
//
// Thread safety: the model is shared read-only; each thread checks with its own workspace (or lets
// the call build one), so checks of different motions may run in parallel threads.

#include <memory>
#include <span>

#include "core/robot/robot_model.hpp"
#include "core/whole_body/inverse_dynamics.hpp"
#include "core/whole_body/joint_trajectory.hpp"
#include "core/whole_body/whole_body_ik.hpp"
#include "core/whole_body/whole_body_metrics.hpp"
#include "core/whole_body/whole_body_target.hpp"

namespace pedilab {

struct WholeBodyOptions {
  IkSettings ik;
  double ground_height = 0.0;  // h of eq. (8) [m]: the planner's ground
};

struct WholeBodyResult {
  JointTrajectory joints;
  DynamicsSeries dynamics;
  WholeBodyMetrics metrics;
  bool ik_ok() const { return metrics.ik_failures.empty(); }
};

// What a thread's successive checks reuse: the IK's and the inverse dynamics' MuJoCo data, whose
// allocation (a few MB each) would otherwise dominate the check of a short motion.
struct WholeBodyWorkspace {
  explicit WholeBodyWorkspace(const std::shared_ptr<const RobotModel>& model) : ik(model), id(model) {}
  IkWorkspace ik;
  InverseDynamicsWorkspace id;
};

// Targets as sample_plan_targets makes them: stretch by stretch, at least 3 per stretch, times
// increasing within a stretch (a stretch's first target may share its time with the last of the
// one before: the two limits at a seam). A sample the IK does
// not reach is recorded in metrics.ik_failures (with time, task and residual) and the run goes on
// from the best posture found; callers must treat a result with failures as failed. Throws
// std::invalid_argument for non-finite targets or times that do not increase.
WholeBodyResult run_whole_body(std::shared_ptr<const RobotModel> model, std::span<const WholeBodyTarget> targets,
                               const WholeBodyOptions& options = {});
// The same into `result` (its storage reused), with `workspace` (of the same model). The IK
// starts from the nominal posture every time: the result does not depend on earlier checks.
void run_whole_body(const std::shared_ptr<const RobotModel>& model, std::span<const WholeBodyTarget> targets,
                    const WholeBodyOptions& options, WholeBodyWorkspace& workspace, WholeBodyResult& result);

}  // namespace pedilab

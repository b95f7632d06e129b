// IK over the series, then differentiation by stretch, then inverse dynamics per sample, then metrics.
#include "core/whole_body/whole_body_pipeline.hpp"

#include <stdexcept>

namespace pedilab {

WholeBodyResult run_whole_body(std::shared_ptr<const RobotModel> model, std::span<const WholeBodyTarget> targets,
                               const WholeBodyOptions& options) {
  WholeBodyWorkspace workspace(model);
  WholeBodyResult result;
  run_whole_body(model, targets, options, workspace, result);
  return result;
}

void run_whole_body(const std::shared_ptr<const RobotModel>& model, std::span<const WholeBodyTarget> targets,
                    const WholeBodyOptions& options, WholeBodyWorkspace& workspace, WholeBodyResult& result) {
  const std::size_t n = targets.size();
  const auto columns = static_cast<Eigen::Index>(n);
  result.metrics = {};
  JointTrajectory& joints = result.joints;
  joints.t.resize(n);
  joints.stretch.resize(n);
  joints.qpos.resize(model->nq(), columns);

  const WholeBodyIk ik(model, options.ik);
  IkWorkspace& ik_workspace = workspace.ik;
  ik.reset(ik_workspace);
  for (std::size_t k = 0; k < n; ++k) {
    const WholeBodyTarget& target = targets[k];
    const IkResult r = ik.solve(target, ik_workspace);
    if (!r.converged) {
      result.metrics.ik_failures.push_back({target.t, r.worst, r.worst_residual(), ik.tolerance(r.worst), r.iterations,
                                            ik.describe_failure(r, target)});
    }
    if (k > 0) result.metrics.ik_iterations_max = std::max(result.metrics.ik_iterations_max, r.iterations);
    joints.t[k] = target.t;
    joints.stretch[k] = target.stretch;
    joints.qpos.col(static_cast<Eigen::Index>(k)) = ik_workspace.configuration();
  }
  result.metrics.ik_trunk_yield_max = ik_workspace.trunk_yield_max();
  result.metrics.ik_trunk_yielded_samples = ik_workspace.trunk_yielded_solves();
  differentiate(*model, joints);

  DynamicsSeries& dyn = result.dynamics;
  const auto joint_count = static_cast<Eigen::Index>(model->joints().size());
  dyn.zmp.resize(2, columns);
  dyn.fz.resize(columns);
  dyn.force.resize(3, columns);
  dyn.moment.resize(3, columns);
  dyn.torques.resize(joint_count, columns);
  dyn.zmp_defined.resize(n);
  dyn.base_residual.resize(columns);
  const InverseDynamics id(model, options.ground_height);
  InverseDynamicsWorkspace& id_workspace = workspace.id;
  for (std::size_t k = 0; k < n; ++k) {
    const auto c = static_cast<Eigen::Index>(k);
    const InverseDynamicsSample s = id.evaluate(joints.qpos.col(c), joints.qvel.col(c), joints.qacc.col(c),
                                                targets[k].phase, targets[k].support, id_workspace,
                                                dyn.torques.col(c));
    dyn.zmp.col(c) = s.zmp;
    dyn.fz(c) = s.force.z();
    dyn.force.col(c) = s.force;
    dyn.moment.col(c) = s.moment;
    dyn.zmp_defined[k] = s.zmp_defined ? 1 : 0;
    dyn.base_residual(c) = s.base_residual;
  }
  measure_dynamics(*model, targets, dyn, result.metrics);
}

}  // namespace pedilab

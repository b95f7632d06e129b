#include "core/robot/model_planner_settings.hpp"

#include <algorithm>
#include <memory>

#include <Eigen/Core>

namespace pedilab {

namespace {

Eigen::Vector3d point(const mjtNum* p) { return Eigen::Map<const Eigen::Vector3d>(p); }

}  // namespace

double leg_reach(const RobotModel& robot) {
  const mjModel* m = robot.mj();
  const std::unique_ptr<mjData, void (*)(mjData*)> data(mj_makeData(m), mj_deleteData);  // at qpos0
  mj_kinematics(m, data.get());
  double reach = 0.0;
  const std::span<const int> left = robot.leg_joints(StepFoot::Left);
  const std::span<const int> right = robot.leg_joints(StepFoot::Right);
  const std::size_t shared = static_cast<std::size_t>(
      std::mismatch(left.begin(), left.end(), right.begin(), right.end()).first - left.begin());
  for (StepFoot foot : {StepFoot::Left, StepFoot::Right}) {
    const std::span<const int> leg = robot.leg_joints(foot);
    if (leg.size() <= shared) continue;  // no joint of its own
    const int body = robot.foot_body(foot);
    const Eigen::Matrix3d rotation = Eigen::Map<const Eigen::Matrix<mjtNum, 3, 3, Eigen::RowMajor>>(data->xmat + 9 * body);
    const Eigen::Vector3d sole = point(data->xpos + 3 * body) + rotation * robot.sole_centre_in_foot(foot);
    const Eigen::Vector3d hip = point(data->xanchor + 3 * robot.joints()[static_cast<std::size_t>(leg[shared])].id);
    reach = std::max(reach, (sole - hip).norm());
  }
  return reach;
}

PlannerSettings planner_settings_for(const RobotModel& robot) {
  PlannerSettings s = planner_settings_for(robot.settings());
  s.gravity = robot.gravity();
  s.leg_reach = leg_reach(robot);
  return s;
}

}  // namespace pedilab

// The leg's reach the robot layer puts into the planner settings (core/robot/model_planner_settings.hpp):
// the hip-to-sole distance of the straight leg, for MuJoCo's humanoid from its MJCF numbers by
// hand, for UT-mu2 the longest the leg gets over its knee's range; the planner settings carry it.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>

#include "core/robot/model_planner_settings.hpp"
#include "core/robot/robot_data.hpp"
#include "core/robot/robot_model.hpp"
#include "tests/whole_body/walk_scenarios.hpp"

namespace pedilab {
namespace {

// The anchor of `hip_joint` to the sole centre with the leg's knee at `knee`.
double hip_to_sole(const std::shared_ptr<const RobotModel>& model, StepFoot foot, const char* hip_joint,
                   const char* knee_joint, double knee) {
  RobotData d(model);
  d.qpos() = Eigen::Map<const Eigen::VectorXd>(model->mj()->qpos0, model->nq());
  d.qpos()(model->joints()[static_cast<std::size_t>(model->joint_index(knee_joint))].qpos) = knee;
  d.update_kinematics();
  const int hip = model->joints()[static_cast<std::size_t>(model->joint_index(hip_joint))].id;
  return (d.sole_centre(foot) - Eigen::Map<const Eigen::Vector3d>(d.mj()->xanchor + 3 * hip)).norm();
}

TEST(LegReach, UtMu2sIsItsLongestLegOverTheKneesRange) {
  const auto model = test::robot();
  const double reach = leg_reach(*model);
  EXPECT_NEAR(reach, 0.3108, 5e-4);  // hip 0.311 m above the sole at the straight leg
  EXPECT_DOUBLE_EQ(planner_settings_for(*model).leg_reach, reach);
  const RobotJoint& knee = model->joints()[static_cast<std::size_t>(model->joint_index("left_knee_flexion"))];
  EXPECT_NEAR(hip_to_sole(model, StepFoot::Left, "left_hip_flexion", "left_knee_flexion", 0.0), reach, 1e-12);
  for (int i = 1; i <= 20; ++i) {
    const double angle = knee.range.lower + (knee.range.upper - knee.range.lower) * i / 20;
    EXPECT_LT(hip_to_sole(model, StepFoot::Left, "left_hip_flexion", "left_knee_flexion", angle), reach) << angle;
  }
  // The COM (0.29 m in the scenarios, bent knees) is lower than the straight leg is long.
  EXPECT_GT(reach, 0.29);
}

TEST(LegReach, TheHumanoidsHipIsItsThighNotItsSharedWaist) {
  const auto model =
      RobotModel::load(std::filesystem::path(PEDILAB_SOURCE_DIR) / "models" / "mujoco-humanoid" / "robot.yaml");
  // humanoid.xml: the thigh (hip joints at its origin) holds the shin 0.01 m inward and 0.403 m
  // down, the shin the foot 0.39 m down; the sole centre is 0.00145 m outward and 0.027 m below the
  // foot frame (robot.yaml's sole: y -0.047 .. 0.0499 on the left foot): 0.82 m down and 8.55 mm
  // inward of the hip.
  EXPECT_NEAR(leg_reach(*model), std::hypot(0.01 - 0.5 * (0.0499 - 0.047), 0.403 + 0.39 + 0.027), 1e-9);
  EXPECT_NEAR(hip_to_sole(model, StepFoot::Right, "right_hip_x", "right_knee", 0.0), leg_reach(*model), 1e-12);
}

}  // namespace
}  // namespace pedilab

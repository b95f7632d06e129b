// The driver's check of a robot at load (core/driver/drivable_check.hpp): every shipped robot is
// drivable as shipped; the servo-gains rule the driver applies names the joint and the actuator
// either way it is broken; the floor is the world's level plane.
#include <gtest/gtest.h>

#include <filesystem>
#include <string>

#include "core/driver/drivable_check.hpp"
#include "core/robot/robot_model.hpp"

namespace pedilab {
namespace {

namespace fs = std::filesystem;

TEST(DrivableCheck, EveryShippedRobotIsDrivable) {
  for (const char* robot : {"ut-mu2/robot.yaml", "ut-mu2/robot-urdf.yaml", "mujoco-humanoid/robot.yaml",
                            "mujoco-humanoid/robot-urdf.yaml"}) {
    const auto model = RobotModel::load(fs::path(PEDILAB_SOURCE_DIR) / "models" / robot);
    RobotProblems problems;
    check_drivable(*model, problems);
    EXPECT_NO_THROW(problems.refuse_if_any()) << robot;
  }
}

TEST(DrivableCheck, ATorqueMotorNeedsGainsAndAPositionServoRunsOnItsOwn) {
  const auto model = RobotModel::load(fs::path(PEDILAB_SOURCE_DIR) / "models/ut-mu2/robot.yaml");
  const mjModel* m = model->mj();
  const RobotJoint& joint = model->joints().front();
  const JointServo servo = read_joint_servo(m, joint, "ut-mu2.xml");
  const MotorGains gains{joint.name, {100.0, 1.0}, SettingSource::RobotYaml};
  JointServo motor = servo;
  motor.kind = ServoKind::TorqueMotor;
  JointServo position = servo;
  position.kind = ServoKind::PositionServo;
  EXPECT_EQ(servo_gains_problem(m, joint, motor, &gains, "ut-mu2.xml"), "");
  EXPECT_EQ(servo_gains_problem(m, joint, position, nullptr, "ut-mu2.xml"), "");
  const std::string missing = servo_gains_problem(m, joint, motor, nullptr, "ut-mu2.xml");
  EXPECT_NE(missing.find("motor_gains: none for joint '" + joint.name + "'"), std::string::npos) << missing;
  const std::string extra = servo_gains_problem(m, joint, position, &gains, "ut-mu2.xml");
  EXPECT_NE(extra.find("joint '" + joint.name + "' is driven by the position servo"), std::string::npos) << extra;
}

TEST(DrivableCheck, TheFloorIsTheWorldsLevelPlane) {
  const auto model = RobotModel::load(fs::path(PEDILAB_SOURCE_DIR) / "models/ut-mu2/robot.yaml");
  std::string problem;
  EXPECT_GE(level_floor_plane(model->mj(), "ut-mu2.xml", problem), 0) << problem;
  EXPECT_TRUE(problem.empty());
}

}  // namespace
}  // namespace pedilab

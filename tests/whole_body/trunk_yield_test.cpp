// The IK's trunk yield (core/whole_body/whole_body_ik.hpp) on MuJoCo's humanoid, whose hips adduct
// only 5 deg: a COM far over the stance sole is out of reach with the trunk upright; with the
// robot's yield the legs meet the COM and feet exactly (re-checked by fresh forward kinematics),
// the stance hip sits at its limit, the trunk turns by less than the yield and the solve says so;
// a reachable target is solved bit for bit as without a yield; the setting is range-checked.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <numbers>

#include <Eigen/Geometry>

#include "core/config/yaml_reader.hpp"
#include "core/config/robot_settings.hpp"
#include "core/robot/robot_data.hpp"
#include "core/whole_body/whole_body_ik.hpp"

namespace pedilab {
namespace {

const std::filesystem::path kHumanoid = std::filesystem::path(PEDILAB_SOURCE_DIR) / "models/mujoco-humanoid/robot.yaml";

std::shared_ptr<const RobotModel> humanoid_with_yield(double degrees) {
  RobotSettings settings = load_robot_settings(kHumanoid);
  settings.trunk_yield = degrees * std::numbers::pi / 180.0;
  return std::make_shared<const RobotModel>(std::move(settings));
}

// Single support on the right sole (at the scenario's y = -0.1), the left sole lifted 2 cm, the
// COM 0.8 m high and `com_y` to the side.
WholeBodyTarget right_stance(double com_y) {
  WholeBodyTarget t;
  t.com = {0.0, com_y, 0.80};
  t.feet.left = {0.0, 0.10, 0.02};
  t.feet.right = {0.0, -0.10, 0.0};
  t.phase = SupportPhase::Single;
  t.support = StepFoot::Right;
  return t;
}

double angle(const Eigen::Matrix3d& r) { return Eigen::AngleAxisd(r).angle(); }

TEST(TrunkYield, TheLegsMeetTheComOutOfTheUprightReachAndTheTrunkTurnsWithinTheYield) {
  constexpr double kComOverTheSole = -0.07;  // 70 mm towards the stance sole; an upright pelvis reaches ~45
  const WholeBodyTarget target = right_stance(kComOverTheSole);

  const auto held = humanoid_with_yield(0.0);
  IkWorkspace held_workspace(held);
  const IkResult without = WholeBodyIk(held).solve(target, held_workspace);
  ASSERT_FALSE(without.converged) << "the premise: out of reach with the trunk upright";

  constexpr double kYieldDeg = 5.0;
  const auto model = humanoid_with_yield(kYieldDeg);
  const WholeBodyIk ik(model);
  IkWorkspace workspace(model);
  const IkResult r = ik.solve(target, workspace);
  ASSERT_TRUE(r.converged) << ik.describe_failure(r, target);
  EXPECT_TRUE(r.trunk_yielded);

  RobotData check(model);
  check.qpos() = workspace.configuration();
  check.update_kinematics();
  constexpr double kLegTasks = 1e-5;  // [m, rad]: the trunk's weight leaves the legs 1e-4 of its share
  EXPECT_LT((check.com() - target.com).norm(), kLegTasks);
  for (StepFoot foot : {StepFoot::Left, StepFoot::Right}) {
    EXPECT_LT((check.sole_centre(foot) - target.feet.of(foot)).norm(), kLegTasks);
    EXPECT_LT(angle(check.body_rotation(model->foot_body(foot))), kLegTasks) << "the soles stay level";
  }
  const double trunk = angle(check.body_rotation(model->trunk_body()));
  EXPECT_GT(trunk, 1e-3) << "the trunk gave way";
  EXPECT_LE(trunk, kYieldDeg * std::numbers::pi / 180.0);
  EXPECT_NEAR(r.residuals[static_cast<std::size_t>(IkTask::TrunkOrientation)], trunk, 1e-9);
  EXPECT_NEAR(workspace.trunk_yield_max(), trunk, 1e-9);
  EXPECT_EQ(workspace.trunk_yielded_solves(), 1);

  const RobotJoint& hip = model->joints()[static_cast<std::size_t>(model->joint_index("right_hip_x"))];
  EXPECT_EQ(workspace.configuration()(hip.qpos), hip.range.upper) << "the stance hip at its adduction limit";
  for (const RobotJoint& j : model->joints()) {
    if (j.limited) {
      EXPECT_TRUE(j.range.contains(workspace.configuration()(j.qpos))) << j.name;
    }
    if (j.held) {
      EXPECT_EQ(workspace.configuration()(j.qpos), j.nominal) << j.name;
    }
  }
}

TEST(TrunkYield, BeyondTheYieldTheSolveStillFailsAndSaysSo) {
  const auto model = humanoid_with_yield(0.5);
  const WholeBodyIk ik(model);
  IkWorkspace workspace(model);
  const WholeBodyTarget target = right_stance(-0.09);
  const IkResult r = ik.solve(target, workspace);
  EXPECT_FALSE(r.converged);
  EXPECT_EQ(workspace.trunk_yielded_solves(), 0);
  EXPECT_FALSE(ik.describe_failure(r, target).empty());
}

TEST(TrunkYield, AReachableTargetIsSolvedBitForBitAsWithoutAYield) {
  const WholeBodyTarget target = right_stance(-0.02);
  const auto held = humanoid_with_yield(0.0);
  const auto yielding = humanoid_with_yield(5.0);
  IkWorkspace a(held);
  IkWorkspace b(yielding);
  const IkResult ra = WholeBodyIk(held).solve(target, a);
  const IkResult rb = WholeBodyIk(yielding).solve(target, b);
  ASSERT_TRUE(ra.converged);
  ASSERT_TRUE(rb.converged);
  EXPECT_FALSE(rb.trunk_yielded);
  EXPECT_EQ(a.configuration(), b.configuration());
  EXPECT_EQ(b.trunk_yielded_solves(), 0);
}

TEST(TrunkYield, TheSettingIsRangeChecked) {
  const auto dir = std::filesystem::temp_directory_path() / "pedilab-trunk-yield-test";
  std::filesystem::create_directories(dir);
  std::filesystem::copy(kHumanoid.parent_path() / "humanoid.xml", dir / "humanoid.xml",
                        std::filesystem::copy_options::overwrite_existing);
  std::ifstream in(kHumanoid);
  std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  const std::string key = "trunk_yield_deg: 5";
  ASSERT_NE(text.find(key), std::string::npos);
  for (const char* value : {"31", "-1"}) {
    std::string bad = text;
    bad.replace(bad.find(key), key.size(), std::string("trunk_yield_deg: ") + value);
    std::ofstream(dir / "robot.yaml") << bad;
    try {
      load_robot_settings(dir / "robot.yaml");
      ADD_FAILURE() << value << " accepted";
    } catch (const ConfigError& e) {
      EXPECT_NE(std::string(e.what()).find("trunk_yield_deg"), std::string::npos) << e.what();
      EXPECT_NE(std::string(e.what()).find("robot.yaml:"), std::string::npos) << e.what();
    }
  }
  std::filesystem::remove_all(dir);
}

}  // namespace
}  // namespace pedilab

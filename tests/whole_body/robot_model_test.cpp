// The UT-mu2 model through the robot-model interface: the physical figures (mass, COM
// heights), the file's joints and limits, sole boxes matching robot.yaml, actuators at the rated
// torque, no self-collision at rest, and robot.yaml refusals naming file, line and key.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <numbers>

#include "core/config/robot_settings.hpp"
#include "core/robot/model_planner_settings.hpp"
#include "core/robot/robot_data.hpp"
#include "core/robot/robot_model.hpp"
#include "tests/support/cli_runner.hpp"
#include "tests/whole_body/walk_scenarios.hpp"

namespace pedilab {
namespace {

namespace fs = std::filesystem;
constexpr double kDeg = std::numbers::pi / 180.0;

// COM height above the soles with both legs at hip pitch, knee and ankle [deg], the soles flat.
double com_height(double hip, double knee, double ankle) {
  const auto model = test::robot();
  RobotData d(model);
  d.qpos() = Eigen::Map<const Eigen::VectorXd>(model->mj()->qpos0, model->nq());
  for (const char* side : {"left", "right"}) {
    d.qpos()(model->joints()[model->joint_index(std::string(side) + "_hip_flexion")].qpos) = hip * kDeg;
    d.qpos()(model->joints()[model->joint_index(std::string(side) + "_knee_flexion")].qpos) = knee * kDeg;
    d.qpos()(model->joints()[model->joint_index(std::string(side) + "_ankle_flexion")].qpos) = ankle * kDeg;
  }
  d.update_kinematics();
  for (StepFoot foot : {StepFoot::Left, StepFoot::Right}) {
    EXPECT_NEAR(d.body_rotation(model->foot_body(foot))(2, 2), 1.0, 1e-9) << "the sole is flat";
  }
  return d.com().z() - d.sole_centre(StepFoot::Left).z();
}

TEST(RobotModel, TotalMassIsTheRobots) {
  EXPECT_NEAR(test::robot()->total_mass(), 6.711, 1e-3);  // the 6.711 kg +- 1 g
}

TEST(RobotModel, ComHeightStraightAndBent) {
  EXPECT_NEAR(com_height(0, 0, 0), 0.309, 3e-3);
  EXPECT_NEAR(com_height(20, 45, 25), 0.291, 3e-3);
}

TEST(RobotModel, InitialPoseStandsOnBothSolesUpright) {
  const auto model = test::robot();
  RobotData d(model);
  d.qpos() = Eigen::Map<const Eigen::VectorXd>(model->mj()->qpos0, model->nq());
  d.update_kinematics();
  EXPECT_TRUE(d.body_rotation(model->trunk_body()).isIdentity(1e-12));
  for (StepFoot foot : {StepFoot::Left, StepFoot::Right}) {
    EXPECT_TRUE(d.body_rotation(model->foot_body(foot)).isIdentity(1e-8)) << "foot frames are level";
    EXPECT_NEAR(d.sole_centre(foot).z(), 0.0, 1e-12) << "soles on the ground";
  }
}

TEST(RobotModel, TwentyRevoluteJointsNamedAndLimitedAsTheFile) {
  const auto model = test::robot();
  ASSERT_EQ(model->joints().size(), 20u);
  EXPECT_EQ(model->nv(), 26);  // free trunk + 20
  const std::string ztk = test::read_file(fs::path(PEDILAB_SOURCE_DIR) / "models/ut-mu2/magnum.ztk");
  for (const RobotJoint& j : model->joints()) {
    EXPECT_EQ(model->mj()->jnt_type[j.id], mjJNT_HINGE) << j.name;
    EXPECT_NE(ztk.find("name: " + j.name + "\njointtype: revolute"), std::string::npos) << j.name;
    EXPECT_TRUE(j.limited) << j.name;
    EXPECT_DOUBLE_EQ(j.torque_limit.upper, 4.8) << "the motor's ctrlrange";
    EXPECT_DOUBLE_EQ(j.torque_limit.lower, -4.8);
    EXPECT_EQ(j.torque_limit.source, "ctrlrange");
  }
  const RobotJoint& knee = model->joints()[model->joint_index("left_knee_flexion")];
  EXPECT_NEAR(knee.range.lower, 0.0, 1e-12);
  EXPECT_NEAR(knee.range.upper, 110 * kDeg, 1e-10);
  const RobotJoint& hip = model->joints()[model->joint_index("right_hip_flexion")];
  EXPECT_NEAR(hip.range.lower, -90 * kDeg, 1e-10);
  EXPECT_NEAR(hip.range.upper, 100 * kDeg, 1e-10);
}

TEST(RobotModel, LegJointsRunFromTheTrunkToTheFoot) {
  const auto model = test::robot();
  const auto leg = model->leg_joints(StepFoot::Left);
  ASSERT_EQ(leg.size(), 6u);
  EXPECT_EQ(model->joints()[static_cast<std::size_t>(leg.front())].name, "left_hip_flexion");
  EXPECT_EQ(model->joints()[static_cast<std::size_t>(leg.back())].name, "left_ankle_abduction");
}

TEST(RobotModel, SoleBoxesAreTheSettingsRectangles) {
  const auto model = test::robot();
  const mjModel* m = model->mj();
  for (StepFoot foot : {StepFoot::Left, StepFoot::Right}) {
    const SoleRectangle& sole = model->settings().foot(foot).sole;
    int boxes = 0;
    for (int g = 0; g < m->ngeom; ++g) {
      if (m->geom_bodyid[g] != model->foot_body(foot)) continue;
      ASSERT_EQ(m->geom_type[g], mjGEOM_BOX);
      ++boxes;
      const Eigen::Map<const Eigen::Vector3d> pos(m->geom_pos + 3 * g), half(m->geom_size + 3 * g);
      EXPECT_NEAR(pos.x() - half.x(), sole.x.lower, 1e-9);
      EXPECT_NEAR(pos.x() + half.x(), sole.x.upper, 1e-9);
      EXPECT_NEAR(pos.y() - half.y(), sole.y.lower, 1e-9);
      EXPECT_NEAR(pos.y() + half.y(), sole.y.upper, 1e-9);
      EXPECT_NEAR(pos.z() - half.z(), sole.z, 1e-9) << "the box's bottom is the sole";
    }
    EXPECT_EQ(boxes, 1);
  }
  // The file's sole is 0.096172 x 0.069172 m; the issue quotes it rounded to 0.096 x 0.069.
  EXPECT_NEAR(model->sole_geometry().length, 0.096, 5e-4);
  EXPECT_NEAR(model->sole_geometry().width, 0.069, 5e-4);
}

TEST(RobotModel, ActuatorsAtEveryJointLimitedToTheRatedTorque) {
  const auto model = test::robot();
  const mjModel* m = model->mj();
  ASSERT_EQ(m->nu, 20);
  for (int a = 0; a < m->nu; ++a) {
    EXPECT_EQ(m->actuator_trntype[a], mjTRN_JOINT);
    EXPECT_NE(model->joint_index(mj_id2name(m, mjOBJ_JOINT, m->actuator_trnid[2 * a])), -1);
    EXPECT_TRUE(m->actuator_ctrllimited[a]);
    EXPECT_DOUBLE_EQ(m->actuator_ctrlrange[2 * a + 1], *model->settings().rated_torque);
    EXPECT_DOUBLE_EQ(m->actuator_ctrlrange[2 * a], -*model->settings().rated_torque);
    EXPECT_DOUBLE_EQ(m->actuator_gear[6 * a], 1.0);
  }
}

// Contacts MuJoCo finds in a posture, other than sole-floor ones.
std::vector<std::string> unexpected_contacts(const Eigen::VectorXd& q) {
  const auto model = test::robot();
  const mjModel* m = model->mj();
  std::unique_ptr<mjData, void (*)(mjData*)> d(mj_makeData(m), mj_deleteData);
  Eigen::Map<Eigen::VectorXd>(d->qpos, m->nq) = q;
  mj_forward(m, d.get());
  std::vector<std::string> out;
  for (int i = 0; i < d->ncon; ++i) {
    const std::string a = mj_id2name(m, mjOBJ_GEOM, d->contact[i].geom1);
    const std::string b = mj_id2name(m, mjOBJ_GEOM, d->contact[i].geom2);
    const bool sole_on_floor = (a == "floor" && b.ends_with("_sole")) || (b == "floor" && a.ends_with("_sole"));
    if (!sole_on_floor) out.push_back(a + " - " + b);
  }
  return out;
}

TEST(RobotModel, NoSelfCollisionStandingOrBent) {
  const auto model = test::robot();
  EXPECT_TRUE(unexpected_contacts(Eigen::Map<const Eigen::VectorXd>(model->mj()->qpos0, model->nq())).empty());
  Eigen::VectorXd bent = model->nominal_configuration();
  bent(model->base_qpos() + 2) -= 0.309 - 0.291;  // knees bent: the trunk is lower
  const auto contacts = unexpected_contacts(bent);
  EXPECT_TRUE(contacts.empty()) << contacts.front();
}

fs::path write_yaml(const std::string& name, const std::string& text) {
  const fs::path dir = fs::temp_directory_path() / ("pedilab-robot-" + std::to_string(::getpid()));
  fs::create_directories(dir);
  fs::copy_file(fs::path(PEDILAB_SOURCE_DIR) / "models/ut-mu2/ut-mu2.xml", dir / "ut-mu2.xml",
                fs::copy_options::overwrite_existing);
  std::ofstream(dir / name) << text;
  return dir / name;
}

std::string load_error(const std::string& text) {
  const fs::path file = write_yaml("robot.yaml", text);
  try {
    RobotModel::load(file);
  } catch (const ConfigError& e) {
    return e.what();
  }
  return "(accepted)";
}

std::string shipped_yaml() { return test::read_file(fs::path(PEDILAB_SOURCE_DIR) / "models/ut-mu2/robot.yaml"); }

std::string replaced(std::string text, const std::string& from, const std::string& to) {
  const auto at = text.find(from);
  EXPECT_NE(at, std::string::npos) << from;
  return text.replace(at, from.size(), to);
}

int line_of(const std::string& text, const std::string& what) {
  const auto at = text.find(what);
  return 1 + static_cast<int>(std::count(text.begin(), text.begin() + static_cast<std::ptrdiff_t>(at), '\n'));
}

// A build without the robot layer plans from robot.yaml alone (standard gravity): for the shipped
// robot, from its MJCF and from its URDF, that is exactly what the loaded model gives the planners.
TEST(RobotSettings, PlannerSettingsFromTheFileAloneAreTheModels) {
  for (const char* file : {"robot.yaml", "robot-urdf.yaml"}) {
    const fs::path yaml = fs::path(PEDILAB_SOURCE_DIR) / "models" / "ut-mu2" / file;
    const PlannerSettings from_model = planner_settings_for(*RobotModel::load(yaml));
    const PlannerSettings from_file = planner_settings_for(load_robot_settings(yaml));
    EXPECT_EQ(from_file.gravity, from_model.gravity) << file;
    EXPECT_EQ(from_file.sole.length, from_model.sole.length) << file;
    EXPECT_EQ(from_file.sole.width, from_model.sole.width) << file;
    EXPECT_EQ(from_file.ground_height, from_model.ground_height) << file;
  }
  // The humanoid's MJCF gives no gravity: MuJoCo's default, which the file alone cannot know.
  const fs::path humanoid = fs::path(PEDILAB_SOURCE_DIR) / "models" / "mujoco-humanoid" / "robot.yaml";
  EXPECT_EQ(planner_settings_for(*RobotModel::load(humanoid)).gravity, 9.81);
  EXPECT_EQ(planner_settings_for(load_robot_settings(humanoid)).gravity, 9.80665);
}

TEST(RobotSettings, ShippedFileLoads) {
  EXPECT_EQ(load_error(shipped_yaml()), "(accepted)");
}

TEST(RobotSettings, RefusalsNameFileLineAndKey) {
  const std::string y = shipped_yaml();
  const std::string file = write_yaml("robot.yaml", "").string();

  std::string bad = replaced(y, "body: left_foot", "body: left_fot");
  EXPECT_EQ(load_error(bad), fmt::format("{}:{}: feet.left.body: no body 'left_fot' in ut-mu2.xml", file,
                                         line_of(bad, "left_fot")));

  bad = replaced(y, "rated_torque: 4.8", "rated_torque: -1");
  EXPECT_EQ(load_error(bad), fmt::format("{}:{}: rated_torque: must be > 0, got '-1'", file, line_of(bad, "-1")));

  bad = replaced(y, "left_knee_flexion: 45", "left_knee_flexoin: 45");
  EXPECT_EQ(load_error(bad), fmt::format("{}:{}: nominal_posture_deg.left_knee_flexoin: no joint 'left_knee_flexoin' "
                                         "in ut-mu2.xml",
                                         file, line_of(bad, "left_knee_flexoin")));

  bad = replaced(y, "left_knee_flexion: 45", "left_knee_flexion: -45");
  EXPECT_NE(load_error(bad).find(fmt::format(":{}: nominal_posture_deg.left_knee_flexion: -0.785398 rad is outside",
                                             line_of(bad, "-45"))),
            std::string::npos)
      << load_error(bad);

  bad = replaced(y, "trunk: body", "trunk: body\ntrunc: body");
  EXPECT_EQ(load_error(bad).rfind(fmt::format("{}:{}: trunc: unknown key", file, line_of(bad, "trunc")), 0), 0u)
      << load_error(bad);

  bad = replaced(y, "x: [-0.041586, 0.054586]", "x: [0.054586, -0.041586]");
  EXPECT_NE(load_error(bad).find("feet.left.sole.x: lower 0.054586 is not below upper -0.041586"), std::string::npos);

  bad = replaced(y, "z: 0.0}", "z: zero}");
  EXPECT_NE(load_error(bad).find("feet.left.sole.z: must be a number, got 'zero'"), std::string::npos);

  bad = replaced(y, "model: ut-mu2.xml", "model: missing.xml");
  EXPECT_NE(load_error(bad).find(fmt::format("{}:{}: model: no such file", file, line_of(bad, "missing.xml"))),
            std::string::npos)
      << load_error(bad);

  bad = replaced(y, "trunk: body", "trunk: left_foot");
  EXPECT_NE(load_error(bad).find("trunk: body 'left_foot' of ut-mu2.xml must be a child of the world with a single "
                                 "free joint"),
            std::string::npos);

  bad = y + "narrowest_stance: 0.05\n";
  EXPECT_EQ(load_error(bad), fmt::format("{}:{}: narrowest_stance: 0.05 m is narrower than the soles' width (0.069172 m): "
                                         "they would overlap",
                                         file, line_of(bad, "narrowest_stance")));

  EXPECT_NE(load_error("model: [").find(file + ":"), std::string::npos) << "YAML syntax errors name the file";
}

// A robot is refused with every problem at once, one line each naming the file, the key and the
// reason (RobotRefused), not stopped at the first: here a nominal posture's joint and a held joint
// misspelt, and another joint's nominal angle outside its range.
TEST(RobotModel, RefusesARobotWithEveryProblemAtOnce) {
  std::string bad = replaced(shipped_yaml(), "right_knee_flexion: 45", "right_knee_flexion: -45");
  bad = replaced(bad, "left_knee_flexion: 45", "left_knee_flexoin: 45");
  bad = replaced(bad, "held_joints: [left_shoulder_flexion", "held_joints: [left_shoulder_flexoin");
  const fs::path file = write_yaml("robot.yaml", bad);
  try {
    RobotModel::load(file);
    FAIL() << "accepted";
  } catch (const RobotRefused& e) {
    const auto line = [&](const std::string& what) { return file.string() + ":" + std::to_string(line_of(bad, what)); };
    EXPECT_THAT(e.problems(),
                ::testing::UnorderedElementsAre(
                    ::testing::StartsWith(line("-45") + ": nominal_posture_deg.right_knee_flexion: -0.785398 rad is "
                                                        "outside the joint range"),
                    line("left_knee_flexoin") + ": nominal_posture_deg.left_knee_flexoin: no joint 'left_knee_flexoin' "
                                                "in ut-mu2.xml",
                    ::testing::HasSubstr("held_joints.left_shoulder_flexoin: no joint 'left_shoulder_flexoin'")));
    const std::string message = e.what();  // one line per problem
    EXPECT_EQ(std::count(message.begin(), message.end(), '\n'), 2) << message;
  }
}

// The planners' narrowest stance: robot.yaml's where it gives one (the humanoid), else the soles'
// width, soles side by side (UT-mu2).
TEST(RobotSettings, TheNarrowestStanceIsTheFilesElseTheSolesWidth) {
  const PlannerSettings ut_mu2 = planner_settings_for(load_robot_settings(fs::path(PEDILAB_SOURCE_DIR) / "models/ut-mu2/robot.yaml"));
  EXPECT_EQ(ut_mu2.narrowest_stance, 0.0);
  EXPECT_EQ(min_stance_width(ut_mu2), ut_mu2.sole.width);
  const PlannerSettings humanoid =
      planner_settings_for(*RobotModel::load(fs::path(PEDILAB_SOURCE_DIR) / "models/mujoco-humanoid/robot.yaml"));
  EXPECT_EQ(humanoid.narrowest_stance, 0.12);
  EXPECT_EQ(min_stance_width(humanoid), 0.12);
  EXPECT_LT(humanoid.sole.width, 0.12);
}

}  // namespace
}  // namespace pedilab

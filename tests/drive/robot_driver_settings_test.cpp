// robot.yaml's `driver:` section: the shipped UT-mu2 values, the simulated robot built from them by
// default (and a per-joint override reaching its servo), and a table of refused inputs with their
// messages (file:line: key: reason).
#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <fstream>

#include <fmt/format.h>

#include "core/driver/simulated_drive.hpp"
#include "tests/support/joint_servos.hpp"
#include "tests/support/cli_runner.hpp"
#include "tests/support/shipped_robot.hpp"

namespace pedilab {
namespace {

namespace fs = std::filesystem;

class RobotDriverSettingsFile : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() / ("pedilab-driver-settings-" + std::to_string(::getpid()));
    fs::create_directories(dir_);
    fs::copy_file(fs::path(PEDILAB_SOURCE_DIR) / "models/ut-mu2/ut-mu2.xml", dir_ / "ut-mu2.xml",
                  fs::copy_options::overwrite_existing);
    shipped_ = test::read_file(test::robot_yaml());
  }
  void TearDown() override { fs::remove_all(dir_); }

  fs::path write(const std::string& text) const {
    std::ofstream(dir_ / "robot.yaml") << text;
    return dir_ / "robot.yaml";
  }
  std::string load_error(const std::string& text) const {
    try {
      RobotModel::load(write(text));
    } catch (const ConfigError& e) {
      return e.what();
    }
    return "(accepted)";
  }
  // The shipped file with its driver section's `from` replaced by `to`.
  std::string with(const std::string& from, const std::string& to) const {
    std::string text = shipped_;
    const auto at = text.find(from, text.find("\ndriver:"));
    EXPECT_NE(at, std::string::npos) << from;
    return text.replace(at, from.size(), to);
  }
  static int line_of(const std::string& text, const std::string& what) {
    const auto at = text.find(what, text.find("\ndriver:"));
    return 1 + static_cast<int>(std::count(text.begin(), text.begin() + static_cast<std::ptrdiff_t>(at), '\n'));
  }

  fs::path dir_;
  std::string shipped_;
};

TEST_F(RobotDriverSettingsFile, TheShippedRobotCarriesUtMu2sDriverValues) {
  const RobotDriverSettings& d = test::shipped_robot()->settings().driver;
  EXPECT_EQ(d.servo->kp, 3000.0);
  EXPECT_EQ(d.servo->kd, 2.0);
  EXPECT_TRUE(d.joint_servos.empty());
  EXPECT_EQ(d.friction, 0.9);
  EXPECT_EQ(d.torsional_friction, 0.005);
  EXPECT_EQ(d.contact_time_constant, 0.002);
  EXPECT_EQ(d.timestep, 0.0005);
  EXPECT_EQ(d.substeps, 2);
}

TEST_F(RobotDriverSettingsFile, TheSimulatedRobotRunsWithTheRobotsSettingsByDefault) {
  const auto model = test::shipped_robot();
  SimulatedDrive sim(model);
  const MujocoRobotSettings& used = sim.robot.settings();
  EXPECT_EQ(used.gains_of("left_knee_flexion")->gains.kp, 3000.0);
  EXPECT_EQ(used.gains_of("left_knee_flexion")->source, SettingSource::RobotYaml);
  EXPECT_EQ(used.friction, 0.9);
  EXPECT_EQ(used.sources.friction, SettingSource::RobotYaml);
  EXPECT_EQ(used.sources.contact, SettingSource::RobotYaml);
  EXPECT_EQ(used.sources.timestep, SettingSource::RobotYaml);
  EXPECT_EQ(used.sources.substeps, SettingSource::RobotYaml);
  EXPECT_TRUE(used.notes.empty());
  EXPECT_DOUBLE_EQ(sim.robot.control_period(), 1e-3);
  EXPECT_EQ(sim.robot.mj_model()->opt.timestep, 0.0005);
  const int knee = model->joint_index("left_knee_flexion");
  EXPECT_EQ(test::servo_field(sim.robot, &JointServo::kp)(knee), 3000.0) << "a knee keeps the robot's gains (no stability reduction)";
  EXPECT_EQ(test::servo_field(sim.robot, &JointServo::kd)(knee), 2.0);
  const mjModel* m = sim.robot.mj_model();
  const int left_sole_geom = m->body_geomadr[model->foot_body(StepFoot::Left)];
  EXPECT_EQ(m->geom_friction[3 * left_sole_geom], 0.9);
  EXPECT_EQ(m->geom_friction[3 * left_sole_geom + 1], 0.005);
  EXPECT_EQ(m->geom_solref[mjNREF * left_sole_geom], 0.002);
}

TEST_F(RobotDriverSettingsFile, AJointsOwnGainsReachItsServo) {
  const std::string text = with("  # joint_servos:", "  joint_servos:\n    left_knee_flexion: {kp: 1500}\n"
                                                    "    right_knee_flexion: {kp: 1200, kd: 1.5}\n  #");
  const auto model = RobotModel::load(write(text));
  const RobotDriverSettings& d = model->settings().driver;
  ASSERT_EQ(d.joint_servos.size(), 2u);
  EXPECT_EQ(d.gains_of("left_knee_flexion")->kp, 1500.0);
  EXPECT_EQ(d.gains_of("left_knee_flexion")->kd, 2.0) << "kd left out: the default's";
  EXPECT_EQ(d.gains_of("left_hip_flexion")->kp, 3000.0);
  MujocoRobot robot(model);
  EXPECT_EQ(test::servo_field(robot, &JointServo::kp)(model->joint_index("left_knee_flexion")), 1500.0);
  EXPECT_EQ(test::servo_field(robot, &JointServo::kp)(model->joint_index("right_knee_flexion")), 1200.0);
  EXPECT_EQ(test::servo_field(robot, &JointServo::kd)(model->joint_index("right_knee_flexion")), 1.5);
  EXPECT_EQ(test::servo_field(robot, &JointServo::kp)(model->joint_index("right_hip_flexion")), 3000.0);
}

TEST_F(RobotDriverSettingsFile, RefusalsNameFileLineKeyAndValue) {
  const std::string file = (dir_ / "robot.yaml").string();
  struct Case {
    std::string from, to;  // in the shipped driver section
    std::string at;        // the text on the refused line
    std::string message;   // after "file:line: "
  };
  const std::vector<Case> cases = {
      {"servo: {kp: 3000, kd: 2}", "servo: {kp: -3000, kd: 2}", "servo:", "driver.servo.kp: must be > 0, got '-3000'"},
      {"servo: {kp: 3000, kd: 2}", "servo: {kp: 0, kd: 2}", "servo:", "driver.servo.kp: must be > 0, got '0'"},
      {"servo: {kp: 3000, kd: 2}", "servo: {kp: 3000, kd: -2}", "servo:", "driver.servo.kd: must be >= 0, got '-2'"},
      {"servo: {kp: 3000, kd: 2}", "servo: {kp: 3000}", "servo:", "driver.servo.kd: missing"},
      {"servo: {kp: 3000, kd: 2}", "servo: {kp: 3000, kd: 2, ki: 1}", "servo:",
       "driver.servo.ki: unknown key (allowed: kp, kd)"},
      {"servo: {kp: 3000, kd: 2}", "servo: 3000", "servo:", "driver.servo: must be a map, got '3000'"},
      {"friction: 0.9", "friction: -0.9", "friction:", "driver.friction: must be > 0, got '-0.9'"},
      {"friction: 0.9", "friction: rubber", "friction:", "driver.friction: must be a number, got 'rubber'"},
      {"friction: 0.9", "frictoin: 0.9", "frictoin:",
       "driver.frictoin: unknown key (allowed: servo, joint_servos, friction, torsional_friction, "
       "contact_time_constant, timestep, substeps)"},
      {"torsional_friction: 0.005", "torsional_friction: -1", "torsional_friction:",
       "driver.torsional_friction: must be >= 0, got '-1'"},
      {"contact_time_constant: 0.002", "contact_time_constant: 0.0007", "contact_time_constant:",
       "driver.contact_time_constant: must be at least two timesteps (0.001 s), got 0.0007"},
      {"timestep: 0.0005", "timestep: 0", "timestep:", "driver.timestep: must be > 0, got '0'"},
      {"substeps: 2", "substeps: 1.5", "substeps:", "driver.substeps: must be an integer, got '1.5'"},
      {"substeps: 2", "substeps: 0", "substeps:", "driver.substeps: must be >= 1, got 0"},
      {"  # joint_servos:", "  joint_servos: [left_knee_flexion]\n  #", "joint_servos:",
       "driver.joint_servos: must be a map of joint: {kp, kd}"},
      {"  # joint_servos:", "  joint_servos:\n    left_knee_flexoin: {kp: 100}\n  #", "left_knee_flexoin",
       "driver.joint_servos.left_knee_flexoin: no joint 'left_knee_flexoin' in ut-mu2.xml"},
      {"  # joint_servos:", "  joint_servos:\n    left_knee_flexion: {kp: -1}\n  #", "left_knee_flexion: {",
       "driver.joint_servos.left_knee_flexion.kp: must be >= 0, got '-1'"},
      {"  # joint_servos:", "  joint_servos:\n    left_knee_flexion: {kp: 1, kd: 1}\n    left_knee_flexion: {kp: 2}\n  #",
       "left_knee_flexion: {kp: 2", "driver.joint_servos.left_knee_flexion: given twice"},
  };
  for (const Case& c : cases) {
    const std::string text = with(c.from, c.to);
    EXPECT_EQ(load_error(text), fmt::format("{}:{}: {}", file, line_of(text, c.at), c.message)) << c.to;
  }
}

// Without `driver:` every setting is the model's or pedilab's: UT-mu2's MJCF gives MuJoCo's default
// contact (friction 1, condim 3, solref 0.02 s) and timestep (2 ms, which does not divide the 1 ms
// control period: pedilab's 0.5 ms, with a note), its torque motors get gains derived from the model.
TEST_F(RobotDriverSettingsFile, WithoutADriverSectionTheModelAndPedilabsDefaultsApply) {
  std::string without = shipped_;
  without.erase(without.find("\n# How a robot driver runs"));
  const auto model = RobotModel::load(write(without));
  EXPECT_FALSE(model->settings().driver.servo);
  const MujocoRobotSettings s = mujoco_robot_settings_for(*model);
  EXPECT_EQ(s.friction, 1.0);
  EXPECT_EQ(s.torsional_friction, 0.0) << "condim 3: no torsional friction";
  EXPECT_EQ(s.contact_time_constant, 0.02);
  EXPECT_EQ(s.contact_damping_ratio, 1.0);
  EXPECT_EQ(s.sources.friction, SettingSource::Model);
  EXPECT_EQ(s.sources.torsional_friction, SettingSource::Model);
  EXPECT_EQ(s.sources.contact, SettingSource::Model);
  EXPECT_EQ(s.timestep, 5e-4);
  EXPECT_EQ(s.substeps, 2);
  EXPECT_EQ(s.sources.timestep, SettingSource::PedilabDefault);
  ASSERT_EQ(s.notes.size(), 1u);
  EXPECT_EQ(s.notes[0], "ut-mu2.xml's timestep 0.002 s does not divide pedilab's 0.001 s control period: the physics "
                        "step is pedilab's, 0.0005 s (2 per 0.001 s control period)");
  ASSERT_EQ(s.motor_gains.size(), model->joints().size());
  for (const MotorGains& g : s.motor_gains) EXPECT_EQ(g.source, SettingSource::PedilabDefault) << g.joint;
  MujocoRobot robot(model);
  EXPECT_EQ(robot.mj_model()->opt.timestep, 5e-4);
  const mjModel* m = robot.mj_model();
  const int sole = m->body_geomadr[model->foot_body(StepFoot::Left)];
  EXPECT_EQ(m->geom_condim[sole], 3);
  EXPECT_EQ(m->geom_friction[3 * sole], 1.0);
  EXPECT_EQ(m->geom_solref[mjNREF * sole], 0.02);
}

// A robot.yaml timestep without substeps must divide the control period; one that does gets them.
TEST_F(RobotDriverSettingsFile, ATimestepWithoutSubstepsMustDivideTheControlPeriod) {
  std::string text = with("  substeps: 2                    # physics steps per control period: 1 ms\n", "");
  text = text.replace(text.find("timestep: 0.0005"), 16, "timestep: 0.00025");
  const auto quarter = RobotModel::load(write(text));
  const MujocoRobotSettings s = mujoco_robot_settings_for(*quarter);
  EXPECT_EQ(s.timestep, 0.00025);
  EXPECT_EQ(s.substeps, 4);
  EXPECT_EQ(s.sources.timestep, SettingSource::RobotYaml);
  EXPECT_EQ(s.sources.substeps, SettingSource::PedilabDefault);
  text = text.replace(text.find("timestep: 0.00025"), 17, "timestep: 0.0003");
  const auto odd = RobotModel::load(write(text));
  try {
    mujoco_robot_settings_for(*odd);
    ADD_FAILURE() << "accepted";
  } catch (const ConfigError& e) {
    EXPECT_EQ(std::string(e.what()), fmt::format("{}:{}: driver.timestep: 0.0003 s does not divide pedilab's 0.001 s "
                                                 "control period: give driver.substeps too",
                                                 (dir_ / "robot.yaml").string(), line_of(text, "timestep:")));
  }
}

}  // namespace
}  // namespace pedilab

// The driver settings robot.yaml leaves out (core/driver/driver_defaults.hpp): the soles' contact is
// what MuJoCo itself makes of the model's sole and floor geoms (checked against the contacts MuJoCo
// generates: solmix weights, priority, an explicit <pair>), refused where the soles disagree or are
// frictionless; the physics step is the model's where it divides the control period and keeps the
// servos stable, else pedilab's 0.5 ms or the largest shorter step that does, with a note.
#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <memory>
#include <regex>

#include <fmt/format.h>

#include "core/driver/driver_defaults.hpp"
#include "core/driver/mujoco_robot.hpp"
#include "tests/drive/drive_fixtures.hpp"
#include "tests/drive/ut_mu2_variant.hpp"
#include "tests/support/cli_runner.hpp"
#include "tests/support/scenarios.hpp"

namespace pedilab {
namespace {

namespace fs = std::filesystem;

class ModelContact : public test::UtMu2Variant {
 protected:
  void SetUp() override {
    UtMu2Variant::SetUp();
    // robot.yaml without the contact keys: the model's values apply.
    for (const char* key : {"friction", "torsional_friction", "contact_time_constant"}) {
      yaml_ = std::regex_replace(yaml_, std::regex(std::string("\n  ") + key + ":[^\n]*"), "");
    }
  }
  // Attributes added to a geom of the MJCF (`name` as written there).
  void add_to_geom(const std::string& name, const std::string& attributes) {
    const std::string tag = "<geom name=\"" + name + "\"";
    const auto at = mjcf_.find(tag);
    ASSERT_NE(at, std::string::npos) << name;
    mjcf_.insert(at + tag.size(), " " + attributes);
  }
  std::string settings_error(const std::shared_ptr<const RobotModel>& model) const {
    try {
      mujoco_robot_settings_for(*model);
    } catch (const ConfigError& e) {
      return e.what();
    }
    return "(accepted)";
  }
};

// The contacts MuJoCo generates between a sole and the floor with the robot standing (sunk 1 mm):
// each must carry the resolved settings.
void expect_mujocos_sole_contacts(const std::shared_ptr<const RobotModel>& model, const MujocoRobotSettings& s,
                                  const std::string& what) {
  const mjModel* m = model->mj();
  std::unique_ptr<mjData, void (*)(mjData*)> d(mj_makeData(m), mj_deleteData);
  Eigen::VectorXd q = test::nominal_on_floor(model);
  q(model->base_qpos() + 2) -= 0.001;
  Eigen::Map<Eigen::VectorXd>(d->qpos, m->nq) = q;
  mj_forward(m, d.get());
  int sole_contacts = 0;
  for (int i = 0; i < d->ncon; ++i) {
    const mjContact& c = d->contact[i];
    const int b1 = m->geom_bodyid[c.geom1], b2 = m->geom_bodyid[c.geom2];
    const int foot = b1 == 0 ? b2 : b1;
    if ((b1 != 0 && b2 != 0) || (foot != model->foot_body(StepFoot::Left) && foot != model->foot_body(StepFoot::Right))) {
      continue;
    }
    ++sole_contacts;
    EXPECT_EQ(c.friction[0], s.friction) << what;
    EXPECT_EQ(c.dim >= 4 ? c.friction[2] : 0.0, s.torsional_friction) << what;
    EXPECT_NEAR(c.solref[0], s.contact_time_constant, 1e-15) << what;
    EXPECT_NEAR(c.solref[1], s.contact_damping_ratio, 1e-15) << what;
  }
  EXPECT_GE(sole_contacts, 8) << what << ": both soles on the floor";
}

TEST_F(ModelContact, AtEqualPriorityTheLargerFrictionAndTheSolmixWeightedSolref) {
  add_to_geom("left_sole", R"(friction="0.8 0.01 0.0001" condim="4" solref="0.004 0.9" solmix="3")");
  add_to_geom("right_sole", R"(friction="0.8 0.01 0.0001" condim="4" solref="0.004 0.9" solmix="3")");
  add_to_geom("floor", R"(friction="0.7 0.02 0.0001" solref="0.01 1")");
  const auto model = load();
  const MujocoRobotSettings s = mujoco_robot_settings_for(*model);
  EXPECT_EQ(s.friction, 0.8);
  EXPECT_EQ(s.torsional_friction, 0.02) << "the floor's, the larger; condim 4 from the soles";
  EXPECT_NEAR(s.contact_time_constant, 0.75 * 0.004 + 0.25 * 0.01, 1e-15) << "solmix 3 : 1";
  EXPECT_NEAR(s.contact_damping_ratio, 0.75 * 0.9 + 0.25 * 1.0, 1e-15);
  EXPECT_EQ(s.sources.friction, SettingSource::Model);
  EXPECT_EQ(s.sources.torsional_friction, SettingSource::Model);
  EXPECT_EQ(s.sources.contact, SettingSource::Model);
  expect_mujocos_sole_contacts(model, s, "solmix");
  // The driver applies them: the simulated robot's own contacts carry the same values.
  MujocoRobot robot(model);
  robot.reset(test::nominal_on_floor(model));
  int checked = 0;
  for (int i = 0; i < robot.mj_data()->ncon; ++i) {
    const mjContact& c = robot.mj_data()->contact[i];
    if (robot.mj_model()->geom_bodyid[c.geom1] != 0 && robot.mj_model()->geom_bodyid[c.geom2] != 0) continue;
    ++checked;
    EXPECT_EQ(c.friction[0], 0.8);
    EXPECT_EQ(c.friction[2], 0.02);
    EXPECT_EQ(c.dim, 4);
    EXPECT_NEAR(c.solref[0], s.contact_time_constant, 1e-15);
  }
  EXPECT_GT(checked, 0);
}

TEST_F(ModelContact, AHigherPriorityGeomDecidesAndAPairReplacesTheCombination) {
  add_to_geom("left_sole", R"(priority="1" friction="0.6 0.003 0.0001" condim="4" solref="0.003 1")");
  add_to_geom("right_sole", R"(priority="1" friction="0.6 0.003 0.0001" condim="4" solref="0.003 1")");
  add_to_geom("floor", R"(friction="1 0.02 0.0001")");
  {
    const auto model = load();
    const MujocoRobotSettings s = mujoco_robot_settings_for(*model);
    EXPECT_EQ(s.friction, 0.6) << "the soles' priority: their smaller friction";
    EXPECT_EQ(s.torsional_friction, 0.003);
    EXPECT_EQ(s.contact_time_constant, 0.003);
    expect_mujocos_sole_contacts(model, s, "priority");
  }
  insert_before_actuators(
      "  <contact>\n"
      "    <pair geom1=\"left_sole\" geom2=\"floor\" condim=\"4\" friction=\"0.75 0.75 0.004 0.0001 0.0001\" "
      "solref=\"0.005 1\"/>\n"
      "    <pair geom1=\"right_sole\" geom2=\"floor\" condim=\"4\" friction=\"0.75 0.75 0.004 0.0001 0.0001\" "
      "solref=\"0.005 1\"/>\n"
      "  </contact>\n");
  const auto model = load();
  const MujocoRobotSettings s = mujoco_robot_settings_for(*model);
  EXPECT_EQ(s.friction, 0.75) << "the <pair>'s";
  EXPECT_EQ(s.torsional_friction, 0.004);
  EXPECT_EQ(s.contact_time_constant, 0.005);
  expect_mujocos_sole_contacts(model, s, "pair");
  // robot.yaml's friction overrides the pair's in the driver's model.
  replace_yaml("driver:\n", "driver:\n  friction: 0.5\n");
  const auto overridden = load();
  const MujocoRobot robot(overridden);
  EXPECT_EQ(robot.settings().sources.friction, SettingSource::RobotYaml);
  for (int p = 0; p < robot.mj_model()->npair; ++p) EXPECT_EQ(robot.mj_model()->pair_friction[5 * p], 0.5);
}

TEST_F(ModelContact, SolesThatDisagreeOrSlipFreelyAreRefusedUnlessRobotYamlSettlesIt) {
  add_to_geom("left_sole", R"(friction="0.8 0.005 0.0001")");
  add_to_geom("right_sole", R"(friction="0.6 0.005 0.0001")");
  add_to_geom("floor", R"(friction="0.5 0.005 0.0001")");
  const std::string file = (dir_ / "robot.yaml").string();
  EXPECT_EQ(settings_error(load()),
            fmt::format("{}:0: driver.friction: missing: the soles' contacts with the floor in ut-mu2.xml differ "
                        "(left_sole: 0.8, right_sole: 0.6); robot.yaml must give driver.friction",
                        file));
  replace_yaml("driver:\n", "driver:\n  friction: 0.7\n");
  EXPECT_EQ(settings_error(load()), "(accepted)");

  SetUp();
  add_to_geom("left_sole", R"(condim="1")");
  add_to_geom("right_sole", R"(condim="1")");
  add_to_geom("floor", R"(condim="1")");
  EXPECT_EQ(settings_error(load()),
            fmt::format("{}:0: driver.friction: missing: the soles' contact with the floor in ut-mu2.xml is "
                        "frictionless (condim 1, friction 1): robot.yaml must give driver.friction",
                        file));
}

// The new refusals through the real executable: exit 2, one line naming the flag, the file and the
// key (the robot is checked as --robot loads it), nothing written.
TEST_F(ModelContact, TheRefusalsAreOneLineNamingFileAndKeyWithExitStatus2) {
  const auto refused = [&](const std::string& what, const std::string& line) {
    const fs::path out = dir_ / "out";
    const auto r = test::run_pedilab({"drive", (test::scenario_folder() / "walk-forward.yaml").string(), "--robot",
                                      write().string(), "--no-plots", "--out", out.string()},
                                     "");
    EXPECT_EQ(r.exit_code, 2) << what << ": " << r.err;
    EXPECT_EQ(r.err, "pedilab drive: --robot: " + line + "\n") << what;
    EXPECT_FALSE(fs::exists(out)) << what;
  };
  const std::string file = (dir_ / "robot.yaml").string();
  // The soles disagree on their friction with the floor.
  add_to_geom("left_sole", R"(friction="0.8 0.005 0.0001")");
  add_to_geom("floor", R"(friction="0.5 0.005 0.0001")");
  refused("soles that differ", fmt::format("{}:0: driver.friction: missing: the soles' contacts with the floor in "
                                           "ut-mu2.xml differ (left_sole: 0.8, right_sole: 1); robot.yaml must give "
                                           "driver.friction",
                                           file));
  // Frictionless soles.
  SetUp();
  add_to_geom("left_sole", R"(condim="1")");
  add_to_geom("right_sole", R"(condim="1")");
  add_to_geom("floor", R"(condim="1")");
  refused("frictionless", fmt::format("{}:0: driver.friction: missing: the soles' contact with the floor in ut-mu2.xml "
                                      "is frictionless (condim 1, friction 1): robot.yaml must give driver.friction",
                                      file));
  // A timestep that does not divide the control period, without substeps.
  SetUp();
  replace_yaml("  timestep: 0.0005 ", "  timestep: 0.0003 ");
  yaml_ = std::regex_replace(yaml_, std::regex("\n  substeps:[^\n]*"), "");
  const int line = 1 + static_cast<int>(std::count(yaml_.begin(), yaml_.begin() + static_cast<std::ptrdiff_t>(
                                                                               yaml_.find("timestep: 0.0003")),
                                                   '\n'));
  refused("timestep", fmt::format("{}:{}: driver.timestep: 0.0003 s does not divide pedilab's 0.001 s control period: "
                                  "give driver.substeps too",
                                  file, line));
  // A joint without a torque limit of its own and no rated_torque (refused as the robot loads:
  // `plan` refuses it too).
  SetUp();
  replace_actuator("left_knee_flexion", R"(<motor name="k" joint="left_knee_flexion"/>)");
  yaml_ = std::regex_replace(yaml_, std::regex("\nrated_torque:[^\n]*"), "");
  refused("no limit", fmt::format("{}:0: rated_torque: missing: joint 'left_knee_flexion' of ut-mu2.xml has no torque "
                                  "limit of its own (one actuator with a forcerange, or a <motor> with a ctrlrange) "
                                  "for the torque ratios",
                                  file));
}

// MuJoCo's humanoid with other timesteps in its MJCF (the shipped one: the original's 5 ms).
class HumanoidStep : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() / ("pedilab-humanoid-step-" + std::to_string(::getpid()));
    fs::create_directories(dir_);
    const fs::path source = fs::path(PEDILAB_SOURCE_DIR) / "models/mujoco-humanoid";
    mjcf_ = test::read_file(source / "humanoid.xml");
    fs::copy_file(source / "robot.yaml", dir_ / "robot.yaml", fs::copy_options::overwrite_existing);
  }
  void TearDown() override { fs::remove_all(dir_); }

  MujocoRobotSettings with_timestep(const std::string& timestep, const std::string& ankle_gains = "") {
    std::string text = std::regex_replace(mjcf_, std::regex("<option timestep=\"[^\"]*\"/>"),
                                          "<option timestep=\"" + timestep + "\"/>");
    if (!ankle_gains.empty()) {
      text = std::regex_replace(text, std::regex("gainprm=\"2000\" biasprm=\"0 -2000 -11\""), ankle_gains);
    }
    std::ofstream(dir_ / "humanoid.xml") << text;
    model_ = RobotModel::load(dir_ / "robot.yaml");
    return mujoco_robot_settings_for(*model_);
  }

  fs::path dir_;
  std::string mjcf_;
  std::shared_ptr<const RobotModel> model_;
};

TEST_F(HumanoidStep, TheModelsStepWhereItDividesThePeriodAndKeepsTheServosStable) {
  const MujocoRobotSettings s = with_timestep("0.001");
  EXPECT_EQ(s.timestep, 0.001);
  EXPECT_EQ(s.substeps, 1);
  EXPECT_EQ(s.sources.timestep, SettingSource::Model);
  EXPECT_TRUE(s.notes.empty());
}

TEST_F(HumanoidStep, TheOriginalFiveMillisecondsBecomePedilabsStepWithANote) {
  // 5 ms does not divide the 1 ms period (and would cut the ankles' gains to a quarter and a fifth:
  // loads h^2 kp / I + 2 h kd / I of 7.7 and 10.6). 1 ms would divide it and keep every load below 2
  // (1.59), but pedilab's 0.5 ms is the cap (driver_defaults.hpp).
  const MujocoRobotSettings s = with_timestep("0.005");
  EXPECT_EQ(s.timestep, 0.0005);
  EXPECT_EQ(s.substeps, 2);
  EXPECT_EQ(s.sources.timestep, SettingSource::PedilabDefault);
  ASSERT_EQ(s.notes.size(), 1u);
  EXPECT_EQ(s.notes[0], "humanoid.xml's timestep 0.005 s does not divide pedilab's 0.001 s control period: the physics "
                        "step is pedilab's, 0.0005 s (2 per 0.001 s control period)");
  const MujocoRobot robot(model_);
  for (const JointServo& servo : robot.servos()) {
    EXPECT_EQ(servo.kp, robot.mj_model()->actuator_gainprm[mjNGAIN * servo.actuator]) << "no gain cut";
  }
  EXPECT_EQ(with_timestep("0.0003").timestep, 0.00025) << "the largest divisor of the period below the model's";
}

TEST_F(HumanoidStep, AStepThatWouldCutGainsShrinksUntilItKeepsThem) {
  // Stiffer ankle rolls: load 4.23 at 1 ms, 2.05 at 0.5 ms, 1.35 at 1/3 ms.
  const MujocoRobotSettings s = with_timestep("0.001", "gainprm=\"4000\" biasprm=\"0 -4000 -30\"");
  EXPECT_EQ(s.substeps, 3);
  EXPECT_DOUBLE_EQ(s.timestep, 1e-3 / 3);
  ASSERT_EQ(s.notes.size(), 1u);
  // 2 / 4.23 of the gains at 1 ms (I = 0.0151 kg m^2 with the armature).
  EXPECT_EQ(s.notes[0], "humanoid.xml's timestep 0.001 s would cut the servo gains of joint 'right_ankle_x' to 47 % "
                        "(stability load 4.23): the physics step is 0.000333333 s (3 per 0.001 s control period), the "
                        "largest up to pedilab's 0.0005 s that keeps every servo stable and the contact time constant at "
                        "least two steps (largest stability load 1.35, joint 'right_ankle_x')");
}

}  // namespace
}  // namespace pedilab

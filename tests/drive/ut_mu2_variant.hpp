#pragma once
// A copy of UT-mu2 (robot.yaml and MJCF) in a temporary folder, with edits: the drive tests' way to
// try model and settings variants (actuators, contact parameters, missing keys) on the real robot.

#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <memory>
#include <regex>
#include <string>

#include <gtest/gtest.h>

#include "core/driver/mujoco_robot.hpp"
#include "tests/support/cli_runner.hpp"
#include "tests/support/robot_settings.hpp"

namespace pedilab::test {

// A copy of UT-mu2 (robot.yaml and MJCF) in a temporary folder, with edits.
class UtMu2Variant : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = std::filesystem::temp_directory_path() / ("pedilab-actuators-" + std::to_string(::getpid()));
    std::filesystem::create_directories(dir_);
    mjcf_ = read_file(std::filesystem::path(PEDILAB_SOURCE_DIR) / "models/ut-mu2/ut-mu2.xml");
    yaml_ = read_file(robot_yaml());
  }
  void TearDown() override { std::filesystem::remove_all(dir_); }

  // Every joint's torque motor as a position servo with the gains of robot.yaml's driver.servo
  // (kp 3000, kd 2) and the motor's limit as its forcerange; driver.servo removed from robot.yaml.
  void use_position_servos() {
    static const std::regex motor(
        R"re(<motor name="(\w+)" joint="(\w+)" gear="1" ctrllimited="true" ctrlrange="-4.8 4.8"/>)re");
    const std::string before = mjcf_;
    mjcf_ = std::regex_replace(mjcf_, motor,
                               R"(<general name="$1" joint="$2" gaintype="fixed" biastype="affine" gainprm="3000" )"
                               R"(biasprm="0 -3000 -2" ctrllimited="true" ctrlrange="-3 3" forcelimited="true" )"
                               R"(forcerange="-4.8 4.8"/>)");
    ASSERT_NE(mjcf_, before);
    ASSERT_EQ(mjcf_.find("<motor"), std::string::npos);
    replace_yaml("  servo: {kp: 3000, kd: 2}", "");
  }
  // The actuator of `joint` replaced by `element` (empty: removed).
  void replace_actuator(const std::string& joint, const std::string& element) {
    const std::regex line("<(motor|general) name=\"" + joint + "\"[^>]*/>");
    ASSERT_TRUE(std::regex_search(mjcf_, line)) << joint;
    mjcf_ = std::regex_replace(mjcf_, line, element);
  }
  void insert_before_actuators(const std::string& text) {
    mjcf_.insert(mjcf_.find("  <actuator>"), text);
  }
  void replace_yaml(const std::string& from, const std::string& to) {
    const auto at = yaml_.find(from);
    ASSERT_NE(at, std::string::npos) << from;
    yaml_.replace(at, from.size(), to);
  }
  // Writes the variant; returns its robot.yaml.
  std::filesystem::path write() const {
    std::ofstream(dir_ / "ut-mu2.xml") << mjcf_;
    std::ofstream(dir_ / "robot.yaml") << yaml_;
    return dir_ / "robot.yaml";
  }
  std::shared_ptr<const RobotModel> load() const { return RobotModel::load(write()); }
  // The driver's ConfigError on the variant ("(accepted)" if none).
  std::string refusal() const {
    const auto model = load();
    try {
      MujocoRobot robot(model);
    } catch (const ConfigError& e) {
      return e.what();
    }
    return "(accepted)";
  }

  std::filesystem::path dir_;
  std::string mjcf_, yaml_;
};

}  // namespace pedilab::test

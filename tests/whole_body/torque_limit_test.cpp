// Each joint's own torque limit (RobotJoint::torque_limit) from its actuator in the model: gear x
// forcerange for a servo, gear x ctrlrange (and forcerange, the smaller on each side) for a motor;
// robot.yaml's rated_torque only for a joint with no limit of its own, and a joint with neither is
// refused. The ratio of a torque is taken against the bound on its own side.
#include <gtest/gtest.h>

#include <unistd.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <limits>
#include <regex>

#include <fmt/format.h>

#include "core/robot/robot_model.hpp"
#include "core/robot/torque_peak.hpp"
#include "tests/support/cli_runner.hpp"
#include "tests/support/robot_settings.hpp"

namespace pedilab {
namespace {

namespace fs = std::filesystem;

TEST(TorqueLimit, ARatioIsAgainstTheBoundOnItsSide) {
  const TorqueLimit limit{-4.8, 3.0, "ctrlrange, forcerange"};
  EXPECT_DOUBLE_EQ(limit.ratio(3.0), 1.0);
  EXPECT_DOUBLE_EQ(limit.ratio(-2.4), 0.5);
  EXPECT_DOUBLE_EQ(limit.bound(-1.0), 4.8);
  EXPECT_DOUBLE_EQ(limit.bound(1.0), 3.0);
  EXPECT_EQ(TorqueLimit({0.0, 3.0, "forcerange"}).ratio(-1.0), std::numeric_limits<double>::infinity())
      << "a torque the actuator cannot apply";
  RobotJoint joint;
  joint.name = "knee";
  joint.torque_limit = limit;
  TorquePeak peak(joint);
  for (const auto& [tau, t] : {std::pair{-4.0, 0.1}, std::pair{2.7, 0.2}, std::pair{-1.0, 0.3}}) {
    peak.add(limit, tau, t);
  }
  EXPECT_DOUBLE_EQ(peak.peak, 4.0);
  EXPECT_DOUBLE_EQ(peak.time, 0.1);
  EXPECT_DOUBLE_EQ(peak.ratio, 0.9) << "2.7 of 3 beats 4.0 of 4.8";
  EXPECT_DOUBLE_EQ(peak.ratio_time, 0.2);
  EXPECT_DOUBLE_EQ(peak.limit, 3.0);
  RobotJoint other;
  other.name = "hip";
  other.torque_limit = {-2.0, 2.0, "rated_torque"};
  TorquePeak hip(other);
  hip.add(other.torque_limit, 2.5, 0.4);
  const TorquePeak peaks[] = {peak, hip};
  const TorqueRatioMax worst(peaks);
  EXPECT_EQ(worst.joint, "hip");
  EXPECT_DOUBLE_EQ(worst.ratio, 1.25);
  EXPECT_DOUBLE_EQ(worst.limit, 2.0);
  EXPECT_EQ(worst.limit_source, "rated_torque");
  EXPECT_EQ(worst.joints_over, 1u);
}

// UT-mu2 with its knee's actuator replaced.
class KneeActuator : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() / ("pedilab-torque-limit-" + std::to_string(::getpid()));
    fs::create_directories(dir_);
    mjcf_ = test::read_file(fs::path(PEDILAB_SOURCE_DIR) / "models/ut-mu2/ut-mu2.xml");
    yaml_ = test::read_file(test::robot_yaml());
  }
  void TearDown() override { fs::remove_all(dir_); }

  std::shared_ptr<const RobotModel> with_knee(const std::string& element) {
    const std::regex knee("<motor name=\"left_knee_flexion\"[^>]*/>");
    std::ofstream(dir_ / "ut-mu2.xml") << std::regex_replace(mjcf_, knee, element);
    std::ofstream(dir_ / "robot.yaml") << yaml_;
    return RobotModel::load(dir_ / "robot.yaml");
  }
  TorqueLimit knee_limit(const std::string& element) {
    const auto model = with_knee(element);
    return model->joints()[static_cast<std::size_t>(model->joint_index("left_knee_flexion"))].torque_limit;
  }

  fs::path dir_;
  std::string mjcf_, yaml_;
};

void expect_limit(const TorqueLimit& limit, double lower, double upper, const std::string& source) {
  EXPECT_DOUBLE_EQ(limit.lower, lower) << source;
  EXPECT_DOUBLE_EQ(limit.upper, upper) << source;
  EXPECT_EQ(limit.source, source);
}

TEST_F(KneeActuator, TheLimitIsTheActuatorsOwn) {
  expect_limit(knee_limit(R"(<motor name="k" joint="left_knee_flexion" gear="2" ctrllimited="true" ctrlrange="-1 1.5"/>)"),
               -2.0, 3.0, "ctrlrange");
  expect_limit(knee_limit(R"(<motor name="k" joint="left_knee_flexion" ctrllimited="true" ctrlrange="-4.8 4.8" )"
                          R"(forcelimited="true" forcerange="-3 3"/>)"),
               -3.0, 3.0, "forcerange");
  expect_limit(knee_limit(R"(<motor name="k" joint="left_knee_flexion" ctrllimited="true" ctrlrange="-4.8 4.8" )"
                          R"(forcelimited="true" forcerange="-6 3"/>)"),
               -4.8, 3.0, "ctrlrange, forcerange");
  // A position servo's ctrlrange is an angle: only its forcerange limits the torque.
  expect_limit(knee_limit(R"(<position name="k" joint="left_knee_flexion" kp="100" ctrllimited="true" ctrlrange="-1 1" )"
                          R"(forcelimited="true" forcerange="-2 2.5"/>)"),
               -2.0, 2.5, "forcerange");
}

TEST_F(KneeActuator, RatedTorqueIsTheFallbackOfAJointWithoutALimitAndWithoutItARefusal) {
  expect_limit(knee_limit(R"(<motor name="k" joint="left_knee_flexion"/>)"), -4.8, 4.8, "rated_torque");
  expect_limit(knee_limit(""), -4.8, 4.8, "rated_torque");
  yaml_ = std::regex_replace(yaml_, std::regex("\nrated_torque:[^\n]*"), "");
  try {
    with_knee("");
    ADD_FAILURE() << "accepted";
  } catch (const ConfigError& e) {
    EXPECT_EQ(std::string(e.what()),
              fmt::format("{}:0: rated_torque: missing: joint 'left_knee_flexion' of ut-mu2.xml has no torque limit of "
                          "its own (one actuator with a forcerange, or a <motor> with a ctrlrange) for the torque ratios",
                          (dir_ / "robot.yaml").string()));
  }
  // Every other joint has its motor's ctrlrange: rated_torque is not needed.
  const auto model = with_knee(R"(<motor name="k" joint="left_knee_flexion" ctrllimited="true" ctrlrange="-3 3"/>)");
  EXPECT_FALSE(model->settings().rated_torque);
}

}  // namespace
}  // namespace pedilab

// A build without the robot layer (PEDILAB_WITH_MUJOCO=OFF) through the real executable: what
// needs the layer is refused before any work with one line naming the option and the reason (exit
// 2, nothing written), the rest plans as usual, and --version shows no MuJoCo. A build with the
// layer runs these commands in the drive, whole-body and render suites instead.
#include <gtest/gtest.h>

#include <unistd.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include "experiments/robot/robot_layer.hpp"
#include "tests/support/cli_runner.hpp"
#include "tests/support/scenarios.hpp"

namespace pedilab {
namespace {

namespace fs = std::filesystem;

class WithoutTheRobotLayer : public ::testing::Test {
 protected:
  void SetUp() override {
    why_ = robot_layer_unbuilt_reason();
    if (!why_) GTEST_SKIP() << "this build has the robot layer";
    dir_ = fs::temp_directory_path() / ("pedilab-no-robot-" + std::to_string(::getpid()));
    fs::create_directories(dir_);
  }
  void TearDown() override { fs::remove_all(dir_); }

  // Runs `pedilab <command> walk-forward --out DIR/out <extra>`.
  test::CliResult run(const std::string& command, const std::vector<std::string>& extra) const {
    std::vector<std::string> args = {command, (test::scenario_folder() / "walk-forward.yaml").string(), "--no-plots",
                                     "--out", (dir_ / "out").string()};
    args.insert(args.end(), extra.begin(), extra.end());
    return test::run_pedilab(args, "");
  }

  const char* why_ = nullptr;
  fs::path dir_;
};

TEST_F(WithoutTheRobotLayer, WhatNeedsItIsRefusedWithOneLineNamingTheOptionAndWhy) {
  const std::string strip = (dir_ / "strip.png").string();
  const struct {
    std::string command;
    std::vector<std::string> extra;
    std::string line;
  } refused[] = {
      {"drive", {}, "pedilab drive: not in this build: "},
      {"drive", {"--mode", "online"}, "pedilab drive: not in this build: "},
      {"plan", {"--whole-body"}, "pedilab plan: --whole-body: not in this build: "},
      {"plan", {"--whole-body", "--render-strip", strip}, "pedilab plan: --whole-body: not in this build: "},
      {"plan", {"--render-strip", strip}, "pedilab plan: --render-strip: not in this build: "},
  };
  for (const auto& c : refused) {
    const test::CliResult r = run(c.command, c.extra);
    EXPECT_EQ(r.exit_code, 2) << c.line;
    EXPECT_EQ(r.err, c.line + why_ + "\n");
    EXPECT_FALSE(fs::exists(dir_ / "out")) << c.line;
    EXPECT_FALSE(fs::exists(strip)) << c.line;
  }
  EXPECT_NE(std::string(why_).find("PEDILAB_WITH_MUJOCO=OFF"), std::string::npos) << why_;
  EXPECT_NE(std::string(why_).find("libmujoco-dev"), std::string::npos) << why_;
}

TEST_F(WithoutTheRobotLayer, PlanningNeedsOnlyTheRobotsSettingsFile) {
  const test::CliResult r = run("plan", {});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_TRUE(fs::exists(dir_ / "out" / "trajectory.csv"));
  EXPECT_FALSE(fs::exists(dir_ / "out" / "joints.csv"));
  // A robot.yaml that does not parse is still refused, naming the file.
  const fs::path bad = dir_ / "robot.yaml";
  std::ofstream(bad) << "model: ut-mu2.xml\ntrunk: [body\n";
  fs::remove_all(dir_ / "out");
  const test::CliResult refused = run("plan", {"--robot", bad.string()});
  EXPECT_EQ(refused.exit_code, 2);
  EXPECT_NE(refused.err.find("--robot: " + bad.string()), std::string::npos) << refused.err;
}

TEST_F(WithoutTheRobotLayer, VersionShowsNoMujoco) {
  const test::CliResult r = test::run_pedilab({"--version"}, "");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_NE(r.out.find("\nMuJoCo: not built\n"), std::string::npos) << r.out;
}

}  // namespace
}  // namespace pedilab

// The same robot from its URDF and its MJCF through the real executable: `plan --whole-body`
// gives the same joint trajectories and inverse dynamics (to rounding), `drive` the same walk to
// within the simulation's own sensitivity to rounding-level model changes (docs/robots.md, "URDF").
#include <gtest/gtest.h>

#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <string>

#include <nlohmann/json.hpp>

#include "reports/report/results_table.hpp"
#include "tests/support/cli_runner.hpp"
#include "tests/support/robot_settings.hpp"
#include "tests/support/scenarios.hpp"

namespace pedilab {
namespace {

namespace fs = std::filesystem;

class UrdfCli : public ::testing::Test {
 protected:
  void SetUp() override { dir_ = fs::temp_directory_path() / ("pedilab-urdf-cli-" + std::to_string(::getpid())); }
  void TearDown() override { fs::remove_all(dir_); }

  // Runs `pedilab <command> walk-forward --robot <robot> ...` and returns its output folder.
  fs::path run(const std::string& command, const std::string& robot, std::vector<std::string> extra = {}) const {
    const fs::path out = dir_ / (command + "-" + fs::path(robot).stem().string());
    std::vector<std::string> args = {command, (test::scenario_folder() / "walk-forward.yaml").string(), "--no-plots",
                                     "--robot", robot, "--out", out.string()};
    args.insert(args.end(), extra.begin(), extra.end());
    const auto r = test::run_pedilab(args, "");
    EXPECT_EQ(r.exit_code, 0) << r.err;
    return out;
  }

  fs::path dir_;
};

std::string urdf_robot() { return std::string(PEDILAB_SOURCE_DIR) + "/models/ut-mu2/robot-urdf.yaml"; }

// The largest |a - b| over the columns whose names pass `keep`, both tables of one shape.
template <typename Keep>
double largest_difference(const fs::path& a_file, const fs::path& b_file, Keep keep) {
  const ResultsTable a = ResultsTable::from_csv(test::read_file(a_file));
  const ResultsTable b = ResultsTable::from_csv(test::read_file(b_file));
  EXPECT_EQ(a.header, b.header);
  EXPECT_EQ(a.rows.size(), b.rows.size());
  EXPECT_FALSE(a.rows.empty());
  double largest = 0.0;
  for (std::size_t r = 0; r < std::min(a.rows.size(), b.rows.size()); ++r) {
    for (const std::string& name : a.header) {
      if (!keep(name)) continue;
      const auto x = a.number(r, name), y = b.number(r, name);
      EXPECT_EQ(x.has_value(), y.has_value()) << name;
      if (x && y) largest = std::max(largest, std::abs(*x - *y));
    }
  }
  return largest;
}

TEST_F(UrdfCli, WholeBodyPlanIsTheMjcfsToRounding) {
  const fs::path mjcf = run("plan", test::robot_yaml(), {"--whole-body"});
  const fs::path urdf = run("plan", urdf_robot(), {"--whole-body"});
  const auto all = [](const std::string&) { return true; };
  // Measured on the development machine: 0 (trajectory), 4e-15 rad (joints), 3.4e-10 N (dynamics).
  EXPECT_EQ(largest_difference(mjcf / "trajectory.csv", urdf / "trajectory.csv", all), 0.0);
  EXPECT_LT(largest_difference(mjcf / "joints.csv", urdf / "joints.csv", all), 1e-12);   // [rad], [m]
  EXPECT_LT(largest_difference(mjcf / "dynamics.csv", urdf / "dynamics.csv", all), 1e-8);  // [N], [N m], [m]
}

TEST_F(UrdfCli, DriveWalksTheSameWithinTheSimulationsSensitivity) {
  const fs::path mjcf = run("drive", test::robot_yaml());
  const fs::path urdf = run("drive", urdf_robot());
  const nlohmann::json a = nlohmann::json::parse(test::read_file(mjcf / "metrics.json"));
  const nlohmann::json b = nlohmann::json::parse(test::read_file(urdf / "metrics.json"));
  EXPECT_FALSE(a.at("fell").get<bool>());
  EXPECT_FALSE(b.at("fell").get<bool>());
  // The soles' contact is statically indeterminate: a change of the model at rounding level (the
  // URDF's frames from rpy, its sole box of another thickness; or, in the MJCF alone, a thinner
  // sole box with the same bottom face) moves the measured COM by about 0.6 mm over this walk.
  const double com = largest_difference(mjcf / "sim.csv", urdf / "sim.csv",
                                        [](const std::string& n) { return n.starts_with("com_") && n.size() == 5; });
  EXPECT_LT(com, 2e-3);  // [m]
  EXPECT_NEAR(a.at("com_error_max").get<double>(), b.at("com_error_max").get<double>(), 1e-3);
}

}  // namespace
}  // namespace pedilab

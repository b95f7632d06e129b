// Plugins (core/planning/plugin.hpp): the example out-of-tree planner loads and plans like a
// built-in one, through the API, the CLI's --plugin and an experiment's plugins:; a plugin of
// another version, a library without the entry points, a missing file and a registration that
// fails half-way are refused with exit 2 and leave the registries as they were.
#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <span>
#include <string>
#include <vector>

#include "core/config/yaml_reader.hpp"
#include "core/planning/plugin.hpp"
#include "experiments/registry/default_registries.hpp"
#include "tests/baselines/forward_walk.hpp"
#include "tests/support/cli_runner.hpp"
#include "tests/support/robot_settings.hpp"

namespace pedilab {
namespace {

namespace fs = std::filesystem;

const std::string kScenario = std::string(PEDILAB_SOURCE_DIR) + "/experiments/scenarios/walk-forward.yaml";

TEST(Plugin, TheExamplePlannerRegistersAndPlansTheWalk) {
  const std::vector<std::string> added = load_plugin(RAMP_ZMP_PLUGIN);
  ASSERT_EQ(added, std::vector<std::string>{"ramp-zmp"});
  const auto& entry = default_registries().planners.at("ramp-zmp");
  EXPECT_EQ(entry.traits.family, PlannerFamily::External);
  EXPECT_TRUE(load_plugin(RAMP_ZMP_PLUGIN).empty()) << "loading the same file again adds nothing";
  ASSERT_EQ(loaded_plugins().size(), 1u);
  EXPECT_EQ(loaded_plugins().front(), fs::canonical(RAMP_ZMP_PLUGIN));

  // Its defining property: the goal COM state of every interval met exactly.
  const auto planner = entry.create(test::robot_planner_settings());
  auto ws = planner->make_workspace();
  const auto commands = test::forward_walk();
  PlannerState state = test::standing_start();
  for (std::size_t k = 0; k < commands.size(); ++k) {
    IntervalPlan plan;
    planner->plan({state, std::span(commands).subspan(k)}, *ws, plan);
    ASSERT_EQ(plan.diagnostics.status, SolveStatus::Solved);
    for (const AxisPlan& axis : plan.axes) {
      EXPECT_NEAR(axis.planned.com_end, axis.problem.desired.com_end, 1e-12) << k;
      EXPECT_NEAR(axis.planned.velocity_end, axis.problem.desired.velocity_end, 1e-12) << k;
    }
    state = plan.end_state();
  }
}

void expect_refused(const std::string& file, const std::string& words) {
  const std::size_t planners = default_registries().planners.entries().size();
  try {
    load_plugin(file);
    ADD_FAILURE() << file << " was loaded";
  } catch (const ConfigError& e) {
    EXPECT_NE(std::string(e.what()).find(file), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find(words), std::string::npos) << e.what();
  }
  EXPECT_EQ(default_registries().planners.entries().size(), planners) << "the registries changed";
}

TEST(Plugin, AnotherVersionIsRefused) {
  expect_refused(OTHER_VERSION_PLUGIN, "built against pedilab 0.0.0-other, this is pedilab " PEDILAB_VERSION_STRING);
}

TEST(Plugin, ALibraryWithoutTheEntryPointsIsRefused) { expect_refused(NOT_A_PLUGIN, "not a pedilab plugin"); }

TEST(Plugin, AMissingFileIsRefused) { expect_refused("/nonexistent/plugin.so", "no such file"); }

TEST(Plugin, AFailedRegistrationLeavesTheRegistriesAsTheyWere) {
  expect_refused(CLASHING_PLUGIN, "'bcr' registered twice");
  EXPECT_EQ(default_registries().planners.find("clash-first"), nullptr);
}

TEST(PluginCli, ListAndPlanLoadIt) {
  const auto list = test::run_pedilab({"list", "--plugin", RAMP_ZMP_PLUGIN}, "");
  ASSERT_EQ(list.exit_code, 0) << list.err;
  EXPECT_NE(list.out.find("ramp-zmp"), std::string::npos) << list.out;
  const fs::path out = fs::path(::testing::TempDir()) / "plugin-plan";
  const auto plan = test::run_pedilab(
      {"plan", kScenario, "--plugin", RAMP_ZMP_PLUGIN, "--planner", "ramp-zmp", "--no-plots", "--out", out.string()}, "");
  ASSERT_EQ(plan.exit_code, 0) << plan.err;
  EXPECT_TRUE(fs::exists(out / "trajectory.csv"));
}

TEST(PluginCli, AnotherVersionIsExitTwoWithOneLine) {
  const auto r = test::run_pedilab({"list", "--plugin", OTHER_VERSION_PLUGIN}, "");
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << r.err;
  EXPECT_NE(r.err.find("built against pedilab 0.0.0-other"), std::string::npos) << r.err;
}

TEST(PluginCli, AnExperimentFileLoadsItsPlugins) {
  const fs::path dir = fs::path(::testing::TempDir()) / "plugin-experiment";
  fs::remove_all(dir);  // a journal left by an earlier run would be resumed
  fs::create_directories(dir);
  std::ofstream(dir / "experiment.yaml") << "name: plugin\nplugins: [" << RAMP_ZMP_PLUGIN
                                         << "]\nplanners: [bcr, ramp-zmp]\nscenarios: [" << kScenario
                                         << "]\nstages: [lipm]\n";
  const auto r = test::run_pedilab({"run", (dir / "experiment.yaml").string(), "--out", (dir / "out").string()}, "");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  std::ifstream results(dir / "out" / "results.csv");
  std::string text((std::istreambuf_iterator<char>(results)), std::istreambuf_iterator<char>());
  EXPECT_NE(text.find("ramp-zmp"), std::string::npos);
}

}  // namespace
}  // namespace pedilab

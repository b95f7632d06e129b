// Plugins (core/planning/plugin.hpp): the example out-of-tree planner loads and plans like a
// built-in one, through the API, the CLI's --plugin and an experiment's plugins:; a plugin's
// stabiliser is listed and drives the robot; a plugin of another version, a library without the
// entry points, a missing file and a registration that fails half-way are refused with exit 2 and
// leave the registries as they were.
#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <span>
#include <string>
#include <vector>

#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include "core/config/yaml_reader.hpp"
#include "core/planning/plugin.hpp"
#include "experiments/registry/default_registries.hpp"
#include "reports/report/results_table.hpp"
#include "tests/baselines/forward_walk.hpp"
#include "tests/support/cli_runner.hpp"
#include "tests/support/robot_settings.hpp"
#include "tests/support/skip_unless_built.hpp"

namespace pedilab {
namespace {

namespace fs = std::filesystem;

const std::string kScenario = std::string(PEDILAB_SOURCE_DIR) + "/experiments/scenarios/walk-forward.yaml";

TEST(Plugin, TheExamplePlannerRegistersAndPlansTheWalk) {
  const std::vector<std::string> added = load_plugin(RAMP_ZMP_PLUGIN);
  ASSERT_EQ(added, std::vector<std::string>{"ramp-zmp"});
  const auto& entry = default_registries().planners.at("ramp-zmp");
  EXPECT_EQ(entry.traits.family, kExternalFamily);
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
  const std::size_t stabilisers = default_registries().stabilisers.entries().size();
  try {
    load_plugin(file);
    ADD_FAILURE() << file << " was loaded";
  } catch (const ConfigError& e) {
    EXPECT_NE(std::string(e.what()).find(file), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find(words), std::string::npos) << e.what();
  }
  EXPECT_EQ(default_registries().planners.entries().size(), planners) << "the registries changed";
  EXPECT_EQ(default_registries().stabilisers.entries().size(), stabilisers) << "the registries changed";
}

TEST(Plugin, AnotherVersionIsRefused) {
  expect_refused(OTHER_VERSION_PLUGIN, "built against pedilab 0.0.0-other, this is pedilab " PEDILAB_VERSION_STRING);
}

TEST(Plugin, ALibraryWithoutTheEntryPointsIsRefused) { expect_refused(NOT_A_PLUGIN, "not a pedilab plugin"); }

TEST(Plugin, AMissingFileIsRefused) { expect_refused("/nonexistent/plugin.so", "no such file"); }

TEST(Plugin, AFailedRegistrationLeavesTheRegistriesAsTheyWere) {
  expect_refused(CLASHING_PLUGIN, "'bcr' registered twice");
  EXPECT_EQ(default_registries().planners.find("clash-first"), nullptr);
  EXPECT_EQ(default_registries().stabilisers.find("clash-stabiliser"), nullptr);
}

TEST(Plugin, AStabiliserRegistersWithItsTraitsAndOptions) {
  ASSERT_EQ(load_plugin(STABILISER_PLUGIN), std::vector<std::string>{"com-shift"});
  const auto& entry = default_registries().stabilisers.at("com-shift");
  EXPECT_FALSE(entry.traits.feedback);
  ASSERT_NE(entry.options.find("shift_y"), nullptr);
  EXPECT_EQ(entry.options.find("shift_y")->range.unit, "m");
}

TEST(PluginCli, APluginsStabiliserIsListedAndDrivesTheRobot) {
  PEDILAB_SKIP_UNLESS_ROBOT_LAYER_BUILT();
  const auto list = test::run_pedilab({"list", "--plugin", STABILISER_PLUGIN, "--json"}, "");
  ASSERT_EQ(list.exit_code, 0) << list.err;
  const nlohmann::json listed = nlohmann::json::parse(list.out);
  EXPECT_TRUE(std::any_of(listed["stabilisers"].begin(), listed["stabilisers"].end(),
                          [](const nlohmann::json& e) { return e["name"] == "com-shift"; }));
  const fs::path out = fs::path(::testing::TempDir()) / "plugin-stabiliser";
  const auto r = test::run_pedilab({"drive", kScenario, "--plugin", STABILISER_PLUGIN, "--stabiliser", "com-shift",
                                    "--stabiliser-option", "shift_y=0.002", "--no-plots", "--out", out.string()},
                                   "");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const nlohmann::json metrics = nlohmann::json::parse(test::read_file(out / "metrics.json"));
  EXPECT_EQ(metrics["stabiliser"], "com-shift");
  EXPECT_DOUBLE_EQ(metrics["stabiliser_options"]["shift_y"].get<double>(), 0.002);
  const ResultsTable sim = ResultsTable::from_csv(test::read_file(out / "sim.csv"));
  int moving = 0;
  for (std::size_t k = 0; k < sim.rows.size(); ++k) {
    if (*sim.number(k, "t") <= 0.0) continue;  // the settling stand before the motion is open loop
    EXPECT_EQ(*sim.number(k, "com_offset_y"), 0.002) << k;  // the stabiliser's signal
    moving += *sim.number(k, "holding") == 0.0;
  }
  EXPECT_GT(moving, 1000);
}

}  // namespace
}  // namespace pedilab

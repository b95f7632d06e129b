// The stepping layers at the command line: `pedilab list` (text, --json) lists them with their
// traits and options; `pedilab drive --mode online --stepping capture-point` records commanded and
// realised placements in footsteps.csv (its existing columns kept), the layer's signals in sim.csv
// and its settings in metrics.json; bad input (an unknown layer, an option unknown or out of
// range, a layer that moves footsteps with --mode playback) exits 2 with one line naming the flag
// and key, and nothing written.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <filesystem>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "reports/report/results_table.hpp"
#include "tests/support/cli_runner.hpp"
#include "tests/support/scenarios.hpp"
#include "tests/support/skip_unless_built.hpp"

namespace pedilab {
namespace {

namespace fs = std::filesystem;
using ::testing::HasSubstr;

TEST(SteppingCli, ListShowsTheSteppingLayersWithTraitsAndOptions) {
  const auto text = test::run_pedilab({"list", "--options"}, "");
  ASSERT_EQ(text.exit_code, 0) << text.err;
  EXPECT_THAT(text.out, HasSubstr("stepping layers (pedilab drive --mode online --stepping NAME"));
  EXPECT_THAT(text.out, HasSubstr("capture-point place"));
  EXPECT_THAT(text.out, HasSubstr("reach_share"));
  const auto json = test::run_pedilab({"list", "--json"}, "");
  ASSERT_EQ(json.exit_code, 0) << json.err;
  const nlohmann::json stepping = nlohmann::json::parse(json.out).at("stepping");
  ASSERT_GE(stepping.size(), 2u);
  EXPECT_EQ(stepping[0]["name"], "none");
  EXPECT_EQ(stepping[0]["traits"]["feedback"], false);
  EXPECT_EQ(stepping[1]["name"], "capture-point");
  EXPECT_EQ(stepping[1]["traits"]["moves_timing"], false);
  EXPECT_EQ(stepping[1]["options"][0]["key"], "gain");
  EXPECT_EQ(stepping[1]["options"][0]["default"], 1.0);
  ASSERT_GE(stepping.size(), 3u);
  EXPECT_EQ(stepping[2]["name"], "step-timing");
  EXPECT_EQ(stepping[2]["traits"]["moves_timing"], true);
  EXPECT_EQ(stepping[2]["traits"]["feedback"], true);
}

TEST(SteppingCli, BadInputExitsTwoWithOneLineNamingTheKey) {
  PEDILAB_SKIP_UNLESS_ROBOT_LAYER_BUILT();
  const fs::path out = fs::temp_directory_path() / ("pedilab-stepping-cli-bad-" + std::to_string(::getpid()));
  const std::string walk = (test::scenario_folder() / "walk-forward.yaml").string();
  const std::pair<std::vector<std::string>, std::string> cases[] = {
      {{"--mode", "online", "--stepping", "nope"}, "--stepping: unknown stepping layer 'nope' (known: none, capture-point"},
      {{"--mode", "online", "--stepping", "capture-point", "--stepping-option", "gain=9"},
       "--stepping-option: gain: 9 is outside [0, 5]"},
      {{"--mode", "online", "--stepping", "capture-point", "--stepping-option", "nope=1"}, "--stepping-option: nope:"},
      {{"--mode", "playback", "--stepping", "capture-point"},
       "--stepping capture-point: playback drives plans made beforehand"},
  };
  for (const auto& [extra, message] : cases) {
    std::vector<std::string> args{"drive", walk, "--no-plots", "--out", out.string()};
    args.insert(args.end(), extra.begin(), extra.end());
    const auto r = test::run_pedilab(args, "");
    EXPECT_EQ(r.exit_code, 2) << message;
    EXPECT_THAT(r.err, HasSubstr(message));
    EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << r.err;
    EXPECT_FALSE(fs::exists(out)) << "nothing written";
  }
}

TEST(SteppingCli, AnOnlineDriveRecordsCommandedAndRealisedPlacements) {
  PEDILAB_SKIP_UNLESS_ROBOT_LAYER_BUILT();
  const fs::path out = fs::temp_directory_path() / ("pedilab-stepping-cli-" + std::to_string(::getpid()));
  fs::remove_all(out);
  const auto r = test::run_pedilab({"drive", (test::scenario_folder() / "walk-forward.yaml").string(), "--no-plots",
                                    "--out", out.string(), "--mode", "online", "--stabiliser", "dcm-tracking",
                                    "--stepping", "capture-point", "--stepping-option", "gain=0.5"},
                                   "");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_THAT(r.out, HasSubstr("stepping capture-point: 4 foot placements moved"));
  const auto metrics = nlohmann::json::parse(test::read_file(out / "metrics.json"));
  EXPECT_EQ(metrics["stepping"], "capture-point");
  EXPECT_EQ(metrics["stepping_options"]["gain"], 0.5);
  EXPECT_EQ(metrics["stepping_active"], true);
  EXPECT_EQ(metrics["comparison"]["playback"]["stepping_active"], false) << "playback cannot move footsteps";
  const ResultsTable steps = ResultsTable::from_csv(test::read_file(out / "footsteps.csv"));
  ASSERT_EQ(steps.rows.size(), 4u);
  EXPECT_EQ(steps.header.front(), "interval");
  EXPECT_EQ(steps.header[11], "peak_total_force_bw") << "the existing columns first, as they were";
  for (std::size_t k = 0; k < steps.rows.size(); ++k) {
    EXPECT_EQ(steps.text(k, "moved_by"), "capture-point") << k;
    // Unpushed, the offset is the tracking error; gain 0.5: the step moved half of it.
    const double dx = *steps.number(k, "realised_x") - *steps.number(k, "commanded_x");
    EXPECT_NEAR(dx, 0.5 * *steps.number(k, "capture_point_offset_x"), 1e-12) << k;
  }
  const ResultsTable sim = ResultsTable::from_csv(test::read_file(out / "sim.csv"));
  EXPECT_TRUE(sim.column("stepping_offset_x") && sim.column("stepping_offset_y"));
  fs::remove_all(out);
}

}  // namespace
}  // namespace pedilab

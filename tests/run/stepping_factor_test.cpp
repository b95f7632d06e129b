// The stepping layers as a factor of an experiment: `stepping:` multiplies the points of the
// driving stages (planner x stabiliser x stepping x scenario x variation), the results carry the
// `stepping` column, the default (`none`) keeps every journal key as it was, the journal
// fingerprints their settings, and the robustness trials run per stepping layer, paired. Bad
// sections are refused at their line.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <map>

#include "core/config/yaml_reader.hpp"
#include "experiments/registry/default_registries.hpp"
#include "experiments/run/experiment_spec.hpp"
#include "experiments/run/points.hpp"
#include "reports/report/results_table.hpp"
#include "tests/support/cli_runner.hpp"
#include "tests/support/scenarios.hpp"
#include "tests/support/skip_unless_built.hpp"

namespace pedilab {
namespace {

namespace fs = std::filesystem;
using ::testing::HasSubstr;

const std::vector<std::string> kStages{"lipm", "whole-body", "drive", "drive-online", "tick"};

class SteppingFactor : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() / ("pedilab-stepping-factor-" + std::to_string(::getpid()) + "-" +
                                        ::testing::UnitTest::GetInstance()->current_test_info()->name());
    fs::remove_all(dir_);
    fs::create_directories(dir_);
  }
  void TearDown() override { fs::remove_all(dir_); }

  fs::path write(const std::string& name, const std::string& body) const {
    const fs::path p = dir_ / (name + ".yaml");
    std::ofstream(p) << body;
    return p;
  }
  static std::string scenario(const char* name) {
    return (test::scenario_folder() / (std::string(name) + ".yaml")).string();
  }
  fs::path dir_;
};

TEST_F(SteppingFactor, TheSteppingLayersMultiplyTheDrivenPoints) {
  const fs::path file = write("e", "name: e\nplanners: [bcr]\nscenarios: [" + scenario("walk-forward") +
                                       "]\nstages: [lipm, drive-online]\nstabilisers: [none, dcm-tracking]\n"
                                       "stepping: [none, {name: cp-2, stepping: capture-point, options: {gain: 2}}]\n");
  const ExperimentSpec spec = load_experiment(file, default_registries(), kStages);
  ASSERT_EQ(spec.stepping.size(), 2u);
  EXPECT_EQ(spec.stepping[1].name, "cp-2");
  EXPECT_EQ(spec.stepping[1].stepping, "capture-point");
  EXPECT_EQ(spec.stepping[1].options.at("gain"), 2.0);
  const std::vector<ExperimentPoint> points = expand_points(spec);
  ASSERT_EQ(points.size(), 2u * 2u);  // stabilisers x stepping
  // stabiliser, then stepping layer: none keeps the key of a run without stepping.
  EXPECT_EQ(points[0].stepping, "none");
  EXPECT_EQ(points[0].key, "bcr|none|walk-forward|base");
  EXPECT_EQ(points[1].stepping, "cp-2");
  EXPECT_EQ(points[1].key, "bcr|none|stepping=cp-2|walk-forward|base");
  EXPECT_EQ(points[3].key, "bcr|dcm-tracking|stepping=cp-2|walk-forward|base");
}

TEST_F(SteppingFactor, WithoutTheKeyTheDrivesStepAsCommanded) {
  const std::string head = "name: e\nplanners: [bcr]\nscenarios: [" + scenario("walk-forward") + "]\n";
  const ExperimentSpec driven = load_experiment(write("a", head + "stages: [lipm, drive]\n"), default_registries(), kStages);
  ASSERT_EQ(driven.stepping.size(), 1u);
  EXPECT_EQ(driven.stepping[0].stepping, "none");
  EXPECT_EQ(expand_points(driven)[0].stepping, "none");
  const ExperimentSpec planned = load_experiment(write("b", head + "stages: [lipm]\n"), default_registries(), kStages);
  EXPECT_EQ(expand_points(planned)[0].stepping, "");
}

TEST_F(SteppingFactor, BadSectionsAreRefusedAtTheirLine) {
  const std::string head = "name: e\nplanners: [bcr]\nscenarios: [" + scenario("walk-forward") + "]\n";
  const std::pair<std::string, std::string> cases[] = {
      {"stages: [lipm, drive]\nstepping: [nope]\n", ":5: stepping[0]: unknown stepping layer 'nope' (known: none"},
      {"stages: [lipm, drive]\nstepping: []\n", ":5: stepping: must be a non-empty list"},
      {"stages: [lipm, drive]\nstepping: [none, none]\n", ":5: stepping[1]: 'none' is named twice"},
      {"stages: [lipm, drive]\nstepping:\n  - {name: c, stepping: capture-point, options: {gain: 9}}\n",
       ":6: stepping[0].options.gain:"},
      {"stages: [lipm, drive]\nstepping:\n  - {name: c, stepping: capture-point, options: {nope: 1}}\n",
       ":6: stepping[0].options.nope: unknown option"},
      {"stages: [lipm, drive]\nstepping:\n  - {name: none, stepping: capture-point}\n",
       ":6: stepping[0].name: 'none' is the registered none"},
      {"stages: [lipm, whole-body]\nstepping: [none, capture-point]\n",
       ":5: stepping: no stage drives the robot (drive, drive-online, tick) and there are no robustness trials"},
      {"stages: [lipm]\nstepping: [none]\nrobustness:\n  trials: 2\n  modes: [online]\n  stepping: [capture-point]\n",
       ":9: robustness.stepping[0]: 'capture-point' is not one of the experiment's stepping layers (none)"},
  };
  for (const auto& [body, message] : cases) {
    const fs::path file = write("bad", head + body);
    try {
      load_experiment(file, default_registries(), kStages);
      ADD_FAILURE() << body;
    } catch (const ConfigError& e) {
      EXPECT_THAT(e.what(), HasSubstr(file.string() + message)) << body;
    }
  }
}

TEST_F(SteppingFactor, ARunCarriesTheSteppingColumnAndFingerprintsIt) {
  PEDILAB_SKIP_UNLESS_ROBOT_LAYER_BUILT();
  const fs::path file = write("e", "name: e\nplanners: [bcr]\nscenarios: [" + scenario("walk-forward") +
                                       "]\nstages: [lipm, drive-online]\nstabilisers: [dcm-tracking]\n"
                                       "stepping: [none, {name: cp, stepping: capture-point, options: {gain: 0.5}}]\n");
  const auto r = test::run_pedilab({"run", file.string(), "--out", (dir_ / "out").string(), "--threads", "2"}, "");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const ResultsTable t = ResultsTable::from_csv(test::read_file(dir_ / "out" / "results.csv"));
  ASSERT_EQ(t.rows.size(), 2u);
  EXPECT_EQ(t.text(0, "stepping"), "none");
  EXPECT_EQ(t.text(1, "stepping"), "cp");
  EXPECT_EQ(t.text(1, "stepping_options"), "gain=0.5");
  EXPECT_EQ(t.text(0, "lipm.com_goal_gap_max"), t.text(1, "lipm.com_goal_gap_max")) << "the plan is the same";
  EXPECT_EQ(t.text(1, "drive_online.status"), "completed");
  EXPECT_THAT(test::read_file(dir_ / "out" / "journal.csv"), HasSubstr("# input,stepping,"));
  EXPECT_THAT(test::read_file(dir_ / "out" / "report.md"), HasSubstr("| bcr / cp |"));
}

TEST_F(SteppingFactor, RobustnessTrialsArePairedAcrossSteppingLayers) {
  PEDILAB_SKIP_UNLESS_ROBOT_LAYER_BUILT();
  const fs::path file =
      write("r", "name: r\nplanners: [bcr]\nscenarios: [" + scenario("walk-forward") +
                     "]\nstages: [lipm]\nstabilisers: [dcm-tracking]\nstepping: [none, capture-point]\n"
                     "robustness:\n  trials: 2\n  seed: 5\n  modes: [online]\n"
                     "  push: {impulse: [0.0, 1.0], duration: 0.1, direction_deg: [0, 360], time: [0.5, 0.9]}\n");
  const auto r = test::run_pedilab({"run", file.string(), "--out", (dir_ / "out").string(), "--threads", "2"}, "");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const ResultsTable trials = ResultsTable::from_csv(test::read_file(dir_ / "out" / "robustness.csv"));
  ASSERT_EQ(trials.rows.size(), 2u * 2u);  // stepping x trials
  for (std::size_t k = 0; k < 2; ++k) {  // trial i: the same disturbance with either layer
    EXPECT_EQ(trials.text(k, "stepping"), "none");
    EXPECT_EQ(trials.text(k + 2, "stepping"), "capture-point");
    EXPECT_EQ(trials.text(k, "impulse"), trials.text(k + 2, "impulse"));
  }
  const ResultsTable summary = ResultsTable::from_csv(test::read_file(dir_ / "out" / "robustness_summary.csv"));
  ASSERT_EQ(summary.rows.size(), 2u);
  EXPECT_EQ(summary.text(1, "stepping"), "capture-point");
  const ResultsTable paired = ResultsTable::from_csv(test::read_file(dir_ / "out" / "paired.csv"));
  ASSERT_EQ(paired.rows.size(), 1u);  // bcr with none against bcr with capture-point
  EXPECT_EQ(paired.text(0, "stepping_a"), "none");
  EXPECT_EQ(paired.text(0, "stepping_b"), "capture-point");
  EXPECT_EQ(paired.text(0, "stabiliser_a"), paired.text(0, "stabiliser_b"));
}

}  // namespace
}  // namespace pedilab

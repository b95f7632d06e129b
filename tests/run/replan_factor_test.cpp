// The replan rate as a factor of an experiment: `replan_every:` multiplies the points of the
// driving stages (beside the stabilisers and stepping layers), `boundary` (the default) keeps every
// journal key as it was and the others add |replan=DT, the rows carry `replan_every` (empty for
// points not driven), the robustness trials pair the rates (online only) trial by trial, and bad
// lists are refused at their line.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include "core/config/yaml_reader.hpp"
#include "experiments/registry/default_registries.hpp"
#include "experiments/run/experiment_spec.hpp"
#include "experiments/run/points.hpp"
#include "experiments/run/replan_every.hpp"
#include "reports/report/results_table.hpp"
#include "tests/support/cli_runner.hpp"
#include "tests/support/scenarios.hpp"
#include "tests/support/skip_unless_built.hpp"

namespace pedilab {
namespace {

namespace fs = std::filesystem;
using ::testing::HasSubstr;

const std::vector<std::string> kStages{"lipm", "whole-body", "drive", "drive-online", "tick"};

class ReplanFactor : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() / ("pedilab-replan-factor-" + std::to_string(::getpid()) + "-" +
                                        ::testing::UnitTest::GetInstance()->current_test_info()->name());
    fs::remove_all(dir_);
    fs::create_directories(dir_);
  }
  void TearDown() override { fs::remove_all(dir_); }
  fs::path write(const std::string& body) const {
    const fs::path p = dir_ / "e.yaml";
    std::ofstream(p) << "name: e\nplanners: [bcr]\nscenarios: [" << (test::scenario_folder() / "walk-forward.yaml").string()
                     << "]\n" << body;
    return p;
  }
  fs::path dir_;
};

TEST(ReplanEvery, ParsesBoundaryAndSecondsAndRefusesTheRest) {
  EXPECT_FALSE(parse_replan_every("boundary"));
  EXPECT_EQ(parse_replan_every("0"), 0.0);
  EXPECT_EQ(parse_replan_every("0.01"), 0.01);
  for (const char* bad : {"", "-0.01", "often", "1e999", "nan", "0.01s"}) {
    EXPECT_THROW(parse_replan_every(bad), std::invalid_argument) << bad;
  }
  EXPECT_EQ(replan_every_label(std::nullopt), "boundary");
  EXPECT_EQ(replan_every_label(0.01), "0.01");
}

TEST_F(ReplanFactor, TheRatesMultiplyTheDrivenPointsAndBoundaryKeepsTheKeys) {
  const ExperimentSpec spec = load_experiment(
      write("stages: [lipm, drive-online]\nstabilisers: [dcm-tracking]\nreplan_every: [boundary, 0, 0.01]\n"),
      default_registries(), kStages);
  ASSERT_EQ(spec.replan_every.size(), 3u);
  const std::vector<ExperimentPoint> points = expand_points(spec);
  ASSERT_EQ(points.size(), 3u);
  EXPECT_FALSE(points[0].replan_every);
  EXPECT_EQ(points[0].key, "bcr|dcm-tracking|walk-forward|base");
  EXPECT_EQ(points[1].replan_every, 0.0);
  EXPECT_EQ(points[1].key, "bcr|dcm-tracking|replan=0|walk-forward|base");
  EXPECT_EQ(points[2].key, "bcr|dcm-tracking|replan=0.01|walk-forward|base");
  const ExperimentSpec plain = load_experiment(write("stages: [lipm, drive]\n"), default_registries(), kStages);
  ASSERT_EQ(plain.replan_every.size(), 1u);
  EXPECT_FALSE(plain.replan_every[0]);
}

TEST_F(ReplanFactor, BadListsAreRefusedAtTheirLine) {
  const std::pair<std::string, std::string> cases[] = {
      {"stages: [lipm, drive-online]\nreplan_every: []\n", ":5: replan_every: must be a non-empty list"},
      {"stages: [lipm, drive-online]\nreplan_every: [-1]\n", ":5: replan_every[0]: must be 'boundary' or seconds >= 0"},
      {"stages: [lipm, drive-online]\nreplan_every: [0, 0]\n", ":5: replan_every[1]: '0' is named twice"},
      {"stages: [lipm, whole-body]\nreplan_every: [0]\n", ":5: replan_every: no stage drives the robot online"},
      {"stages: [lipm]\nrobustness:\n  trials: 2\n  modes: [playback]\n  replan_every: [0]\n",
       ":8: robustness.replan_every[0]: only online trials replan: modes has no online"},
      {"stages: [lipm]\nrobustness:\n  trials: 2\n  modes: [online]\n  replan_every: [often]\n",
       ":8: robustness.replan_every[0]: must be 'boundary' or seconds >= 0"},
  };
  for (const auto& [body, message] : cases) {
    const fs::path file = write(body);
    try {
      load_experiment(file, default_registries(), kStages);
      ADD_FAILURE() << body;
    } catch (const ConfigError& e) {
      EXPECT_THAT(e.what(), HasSubstr(file.string() + message)) << body;
    }
  }
}

TEST_F(ReplanFactor, ARunCarriesTheColumnAndTheTrialsArePairedAcrossRates) {
  PEDILAB_SKIP_UNLESS_ROBOT_LAYER_BUILT();
  const fs::path file =
      write("stages: [lipm, drive-online]\nstabilisers: [dcm-tracking]\nreplan_every: [boundary, 0]\n"
            "robustness:\n  trials: 2\n  seed: 5\n  modes: [playback, online]\n  replan_every: [boundary, 0]\n"
            "  push: {impulse: [0.0, 1.0], duration: 0.1, direction_deg: [0, 360], time: [0.5, 0.9]}\n");
  const auto r = test::run_pedilab({"run", file.string(), "--out", (dir_ / "out").string(), "--threads", "2"}, "");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const ResultsTable t = ResultsTable::from_csv(test::read_file(dir_ / "out" / "results.csv"));
  ASSERT_EQ(t.rows.size(), 2u);
  EXPECT_EQ(t.text(0, "replan_every"), "boundary");
  EXPECT_EQ(t.text(1, "replan_every"), "0");
  EXPECT_EQ(t.text(1, "drive_online.status"), "completed");
  // The report keeps the rates apart (no table mixes them).
  const std::string report = test::read_file(dir_ / "out" / "report.md");
  EXPECT_THAT(report, HasSubstr("| bcr / replan boundary |"));
  EXPECT_THAT(report, HasSubstr("| bcr / replan 0 |"));
  const ResultsTable trials = ResultsTable::from_csv(test::read_file(dir_ / "out" / "robustness.csv"));
  // playback at the boundary only; online at both rates: 3 cases x 2 trials.
  ASSERT_EQ(trials.rows.size(), 3u * 2u);
  int playback_replanned = 0;
  for (std::size_t k = 0; k < trials.rows.size(); ++k) {
    playback_replanned += trials.text(k, "mode") == "playback" && trials.text(k, "replan_every") != "boundary";
  }
  EXPECT_EQ(playback_replanned, 0);
  const ResultsTable paired = ResultsTable::from_csv(test::read_file(dir_ / "out" / "paired.csv"));
  ASSERT_EQ(paired.rows.size(), 1u);  // online: boundary against every tick
  EXPECT_EQ(paired.text(0, "mode"), "online");
  EXPECT_EQ(paired.text(0, "replan_every_a"), "boundary");
  EXPECT_EQ(paired.text(0, "replan_every_b"), "0");
  EXPECT_EQ(paired.text(0, "trials"), "2");
}

}  // namespace
}  // namespace pedilab

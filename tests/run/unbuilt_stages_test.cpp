// The experiment loader against stages the build lacks, given here (so every configuration runs
// it): each such stage is skipped, and so is what is built on it (the whole-body check's figures,
// report strips of either source, the robustness trials and the stabilisers on the driver), each
// with one line naming what and why; the rest loads as it would, and a bad value in a skipped part
// is still refused.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include "core/config/yaml_reader.hpp"
#include "experiments/registry/default_registries.hpp"
#include "experiments/run/experiment_spec.hpp"
#include "tests/support/scenarios.hpp"

namespace pedilab {
namespace {

namespace fs = std::filesystem;

const UnbuiltNames kUnbuilt = {{"whole-body", "no IK in this build"}, {"drive", "no simulator in this build"}};

class UnbuiltStages : public ::testing::Test {
 protected:
  void SetUp() override {
    file_ = fs::temp_directory_path() / ("pedilab-unbuilt-" + std::to_string(::getpid()) + ".yaml");
  }
  void TearDown() override { fs::remove(file_); }

  ExperimentSpec load(const std::string& robustness) const {
    std::ofstream(file_) << "name: u\nplanners: [bcr]\nscenarios: [" << (test::scenario_folder() / "walk-forward.yaml").string()
                         << "]\nstages: [lipm, whole-body, drive]\nfigures:\n"
                         << "  fig6: {planner: bcr, scenario: walk-forward}\n"
                         << "  fig7: {planner: bcr, scenario: walk-forward}\n"
                         << "  fig14: {planner: bcr, scenario: walk-forward}\n"
                         << "report:\n  strips:\n"
                         << "    - {planner: bcr, scenario: walk-forward, source: drive}\n"
                         << "    - {planner: bcr, scenario: walk-forward}\n"
                         << "robustness:\n" << robustness;
    return load_experiment(file_, default_registries(), {"lipm"}, kUnbuilt);
  }
  fs::path file_;
};

TEST_F(UnbuiltStages, SkipWhatIsBuiltOnThemWithOneLineEach) {
  const ExperimentSpec spec = load("  trials: 2\n  modes: [playback]\n");
  EXPECT_EQ(spec.stages, std::vector<std::string>{"lipm"});
  EXPECT_EQ(spec.unbuilt_stages, (std::vector<std::string>{"whole-body", "drive"}));
  ASSERT_EQ(spec.figures.size(), 1u);
  EXPECT_EQ(spec.figures.begin()->first, "fig6");
  EXPECT_TRUE(spec.strips.empty());
  EXPECT_FALSE(spec.robustness);
  const std::string f = file_.string() + ": ";
  EXPECT_EQ(spec.skipped, (std::vector<std::string>{
                              f + "stages[1]: 'whole-body' skipped: no IK in this build",
                              f + "stages[2]: 'drive' skipped: no simulator in this build",
                              f + "figures.fig7: skipped with the stage 'whole-body': no IK in this build",
                              f + "figures.fig14: skipped with the stage 'whole-body': no IK in this build",
                              f + "report.strips[0]: skipped with the stage 'drive': no simulator in this build",
                              f + "report.strips[1]: skipped with the stage 'whole-body': no IK in this build",
                              f + "robustness: skipped with the stage 'drive': no simulator in this build",
                          }));
}

TEST_F(UnbuiltStages, TheStabilisersGoWithTheDriveStage) {
  std::ofstream(file_) << "name: u\nplanners: [bcr]\nscenarios: ["
                       << (test::scenario_folder() / "walk-forward.yaml").string()
                       << "]\nstages: [lipm, drive]\nstabilisers: [none, dcm-tracking]\n";
  const ExperimentSpec spec = load_experiment(file_, default_registries(), {"lipm"}, kUnbuilt);
  EXPECT_FALSE(spec.drives());
  EXPECT_EQ(spec.skipped.back(),
            file_.string() + ": stabilisers: skipped with the stage 'drive': no simulator in this build");
}

TEST_F(UnbuiltStages, ABadValueInASkippedPartIsStillRefused) {
  try {
    load("  trials: 2\n  modes: [sideways]\n");
    ADD_FAILURE() << "a bad robustness mode was accepted";
  } catch (const ConfigError& e) {
    EXPECT_THAT(e.what(), ::testing::HasSubstr(file_.string() + ":15: robustness.modes"));
  }
}

}  // namespace
}  // namespace pedilab

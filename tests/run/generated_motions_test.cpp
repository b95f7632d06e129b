// Generated motions (experiments/scenario/generated_motions.hpp): reproducible from the seed (a
// motion never depends on the count), within their ranges, each a valid scenario that the planner
// plans; read and refused at their line; a run writes them into its folder and journals them, and
// refuses ranges beyond the robot's reach.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <unistd.h>

#include <cmath>
#include <filesystem>
#include <fstream>

#include "experiments/registry/default_registries.hpp"
#include "experiments/run/experiment_spec.hpp"
#include "experiments/scenario/generated_motions.hpp"
#include "experiments/scenario/scenario.hpp"
#include "reports/report/results_table.hpp"
#include "tests/support/cli_runner.hpp"
#include "tests/support/skip_unless_built.hpp"

namespace pedilab {
namespace {

namespace fs = std::filesystem;
using ::testing::HasSubstr;

MotionGenerator ranges() {
  MotionGenerator g;
  g.count = 6;
  g.seed = 5;
  g.steps = {3, 7};
  g.step_length = {0.0, 0.06};
  g.step_width = {0.09, 0.11};
  g.T = {0.5, 0.8};
  g.turn_deg = {-30, 30};
  g.side_kick = 0.3;
  g.stop = 0.5;
  return g;
}

TEST(GeneratedMotions, AreReproducibleAndAMotionNeverDependsOnTheCount) {
  const auto a = generate_motions(ranges(), 0), b = generate_motions(ranges(), 0);
  ASSERT_EQ(a.size(), 6u);
  for (std::size_t i = 0; i < a.size(); ++i) EXPECT_EQ(a[i].text, b[i].text);
  MotionGenerator fewer = ranges();
  fewer.count = 2;
  EXPECT_EQ(generate_motions(fewer, 0)[1].text, a[1].text);
  MotionGenerator other = ranges();
  other.seed = 6;
  EXPECT_NE(generate_motions(other, 0)[0].text, a[0].text);
  EXPECT_NE(generate_motions(ranges(), 1)[0].text, a[0].text) << "another block, other motions";
  EXPECT_EQ(a[3].name, "gen0-3");
}

TEST(GeneratedMotions, StayInTheirRangesAndAreValidScenarios) {
  int stops = 0;
  for (const GeneratedScenario& g : generate_motions(ranges(), 0)) {
    const Scenario s = parse_scenario(g.text, g.name);
    EXPECT_EQ(s.name, g.name);
    int steps = 0;
    for (std::size_t k = 0; k < s.steps.size(); ++k) {
      const StepCommand& c = s.steps[k];
      if (c.foot == StepFoot::Stay) continue;  // the stop: 0.4 s
      EXPECT_GE(c.T, 0.5 - 1e-9);
      EXPECT_LE(c.T, 0.8 + 1e-9);
      ++steps;
      if (k > 0 && s.steps[k - 1].foot != StepFoot::Stay) {
        EXPECT_NE(c.foot, s.steps[k - 1].foot) << "feet alternate";
      }
    }
    const bool stopped = s.steps.back().foot == StepFoot::Stay;
    stops += stopped;
    // The L/R steps: 3 to 7, and the closing step with a stop.
    EXPECT_GE(steps, 3 + (stopped ? 1 : 0));
    EXPECT_LE(steps, 7 + (stopped ? 1 : 0));
    // The width between the feet at every stance stays within [0.09 - a side shift, 0.11 + one].
    Feet feet = s.initial.feet;
    for (const StepCommand& c : s.steps) {
      if (c.foot == StepFoot::Stay) continue;
      feet.of(c.foot) = c.target;
      const double width = (feet.left - feet.right).head<2>().norm();
      EXPECT_GE(width, 0.09 - 1e-3);
      EXPECT_LE(width, std::hypot(0.06, 0.11 + kSideShift) + 1e-3);
    }
  }
  EXPECT_GT(stops, 0);
  EXPECT_LT(stops, 6) << "stop: 0.5 over six motions";
  EXPECT_NEAR(longest_generated_step(ranges()), std::hypot(0.06, 0.11 + kSideShift), 1e-12);
}

fs::path scratch(const std::string& name) {
  const fs::path dir = fs::temp_directory_path() / ("pedilab-generated-" + std::to_string(::getpid()) + "-" + name);
  fs::remove_all(dir);
  fs::create_directories(dir);
  return dir;
}

const char* kHead = "name: g\nplanners: [bcr]\nstages: [lipm]\nscenarios:\n";

TEST(GeneratedMotions, AreReadIntoTheExperimentAndRefusedAtTheirLine) {
  const fs::path dir = scratch("read");
  const fs::path file = dir / "g.yaml";
  std::ofstream(file) << kHead << "  - generate: {count: 3, seed: 2, steps: [4, 6], turn_deg: [0, 45]}\n";
  const ExperimentSpec spec = load_experiment(file, default_registries(), {"lipm"});
  ASSERT_EQ(spec.scenarios.size(), 3u);
  EXPECT_EQ(spec.scenarios[2].name, "gen0-2");
  EXPECT_EQ(spec.generated_scenarios.size(), 3u);
  EXPECT_TRUE(spec.scenario_files.empty());
  const std::pair<std::string, std::string> cases[] = {
      {"  - generate: {seed: 1}\n", ":5: scenarios[0].generate.count: missing"},
      {"  - generate: {count: 2, steps: [4.5, 6]}\n", ":5: scenarios[0].generate.steps: must be whole numbers"},
      {"  - generate: {count: 2, steps: [2, 4], turn_deg: [0, 90]}\n",
       ":5: scenarios[0].generate.turn_deg: 90 deg over 2 steps turns 45.0 deg per step, beyond the 15 a step may"},
      {"  - generate: {count: 2, stop: 2}\n", ":5: scenarios[0].generate.stop: must lie within [0, 1], got 2"},
      {"  - generate: {count: 2, gait: trot}\n", ":5: scenarios[0].generate.gait: unknown key"},
      {"  - {count: 2}\n", ":5: scenarios[0].count: unknown key"},
  };
  for (const auto& [body, message] : cases) {
    std::ofstream(file) << kHead << body;
    try {
      load_experiment(file, default_registries(), {"lipm"});
      ADD_FAILURE() << body;
    } catch (const ConfigError& e) {
      EXPECT_THAT(e.what(), HasSubstr(file.string() + message));
    }
  }
  fs::remove_all(dir);
}

TEST(GeneratedMotions, ARunWritesThemIntoItsFolderPlansThemAndJournalsThem) {
  const fs::path dir = scratch("run");
  const fs::path file = dir / "g.yaml";
  std::ofstream(file) << kHead << "  - generate: {count: 2, seed: 4, steps: [3, 5], step_length: [0.02, 0.05], turn_deg: [-20, 20]}\n";
  const auto r = test::run_pedilab({"run", file.string(), "--out", (dir / "out").string()}, "");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const auto written = generate_motions(load_experiment(file, default_registries(), {"lipm"}).motion_generators[0], 0);
  EXPECT_EQ(test::read_file(dir / "out" / "scenarios" / "gen0-1.yaml"), written[1].text);
  const ResultsTable t = ResultsTable::from_csv(test::read_file(dir / "out" / "results.csv"));
  ASSERT_EQ(t.rows.size(), 2u);
  EXPECT_EQ(t.text(1, "scenario"), "gen0-1");
  EXPECT_EQ(t.text(1, "lipm.status"), "ok");
  EXPECT_THAT(test::read_file(dir / "out" / "journal.csv"), HasSubstr("generated gen0-1"));
  fs::remove_all(dir);
}

TEST(GeneratedMotions, RangesBeyondTheRobotsReachAreRefused) {
  PEDILAB_SKIP_UNLESS_ROBOT_LAYER_BUILT();  // the reach comes from the robot model
  const fs::path dir = scratch("reach");
  const fs::path file = dir / "g.yaml";
  std::ofstream(file) << kHead << "  - generate: {count: 2, step_length: [0.1, 0.29]}\n";
  const auto r = test::run_pedilab({"run", file.string(), "--out", (dir / "out").string()}, "");
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_THAT(r.err, HasSubstr(file.string() + ":5: scenarios[0].generate: a step of up to 0.305 m from the stance foot"));
  EXPECT_THAT(r.err, HasSubstr("beyond the robot's step reach 0.224 m"));
  EXPECT_FALSE(fs::exists(dir / "out" / "results.csv"));
  fs::remove_all(dir);
}

}  // namespace
}  // namespace pedilab

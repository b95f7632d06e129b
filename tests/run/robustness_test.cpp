// Robustness trials: the Wilson interval and the exact McNemar test against hand-computed cases,
// draws that depend on (seed, trial) alone, bad sections refused at their line, and a run whose
// rows are identical whatever the thread count (paired: every planner meets trial i's push).
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include "experiments/registry/default_registries.hpp"
#include "experiments/run/experiment_spec.hpp"
#include "experiments/run/robustness/fall_statistics.hpp"
#include "experiments/run/robustness/trial_draw.hpp"
#include "reports/report/results_table.hpp"
#include "tests/support/cli_runner.hpp"
#include "tests/support/scenarios.hpp"
#include "tests/support/skip_unless_built.hpp"

namespace pedilab {
namespace {

namespace fs = std::filesystem;
using ::testing::HasSubstr;

TEST(FallStatistics, WilsonIntervalMatchesHandComputedCases) {
  // p = 3/10, z = 1.96: centre (0.3 + 0.19208) / 1.38415 = 0.35548, half-width
  // 1.95996 / 1.38415 * sqrt(0.021 + 0.0096036) = 0.24769.
  const auto [lo, hi] = wilson_interval(3, 10);
  EXPECT_NEAR(lo, 0.10779, 1e-5);
  EXPECT_NEAR(hi, 0.60322, 1e-5);
  const auto [lo0, hi0] = wilson_interval(0, 100);  // no fall in 100: [0, 3.7 %]
  EXPECT_EQ(lo0, 0.0);
  EXPECT_NEAR(hi0, 0.036994, 1e-5);
  const auto [lo1, hi1] = wilson_interval(100, 100);
  EXPECT_NEAR(lo1, 1.0 - 0.036994, 1e-5);
  EXPECT_EQ(hi1, 1.0);
  EXPECT_EQ(wilson_interval(0, 0), (std::pair<double, double>{0.0, 1.0}));
}

TEST(FallStatistics, ExactMcNemarMatchesTheBinomialTail) {
  EXPECT_DOUBLE_EQ(mcnemar_exact_p(1, 6), 2.0 * (1 + 7) / 128.0);  // 2 P(X <= 1), X ~ B(7, 1/2)
  EXPECT_DOUBLE_EQ(mcnemar_exact_p(6, 1), 2.0 * (1 + 7) / 128.0);
  EXPECT_DOUBLE_EQ(mcnemar_exact_p(0, 5), 2.0 / 32.0);
  EXPECT_DOUBLE_EQ(mcnemar_exact_p(3, 3), 1.0);
  EXPECT_DOUBLE_EQ(mcnemar_exact_p(0, 0), 1.0);
  EXPECT_NEAR(mcnemar_exact_p(10, 30), 0.002221, 1e-6);  // 2 P(X <= 10), X ~ B(40, 1/2)
}

RobustnessSpec section() {
  RobustnessSpec s;
  s.trials = 50;
  s.seed = 7;
  s.push.impulse = {0.0, 3.0};
  s.perturb.mass_scale = 0.1;
  s.perturb.trunk_com_offset = 0.005;
  s.perturb.friction = UniformRange{0.6, 1.0};
  s.perturb.servo_gain_scale = 0.2;
  s.perturb.latency = {0.0, 0.002};
  return s;
}

TEST(TrialDraws, DependOnTheSeedAndTrialAloneAndStayInTheirRanges) {
  const RobustnessSpec s = section();
  for (int t = 0; t < 50; ++t) {
    const TrialDraw a = draw_trial(s, t, 22), b = draw_trial(s, t, 22);
    EXPECT_EQ(a.impulse, b.impulse);
    EXPECT_EQ(a.mass_scales, b.mass_scales);
    EXPECT_EQ(a.noise_seed, b.noise_seed);
    EXPECT_TRUE(a.impulse >= 0.0 && a.impulse <= 3.0);
    EXPECT_TRUE(a.direction_deg >= 0.0 && a.direction_deg <= 360.0);
    EXPECT_LE(a.trunk_com_offset.norm(), 0.005);
    EXPECT_TRUE(a.friction >= 0.6 && a.friction <= 1.0);
    EXPECT_TRUE(a.servo_gain_scale >= 0.8 && a.servo_gain_scale <= 1.2);
    EXPECT_TRUE(a.latency >= 0.0 && a.latency <= 0.002);
    for (double m : a.mass_scales) EXPECT_TRUE(m >= 0.9 && m <= 1.1);
    EXPECT_NEAR(a.push_force().norm() * a.push_duration, a.impulse, 1e-12);
  }
  EXPECT_NE(draw_trial(s, 0, 22).impulse, draw_trial(s, 1, 22).impulse);
  RobustnessSpec other = s;
  other.seed = 8;
  EXPECT_NE(draw_trial(other, 0, 22).impulse, draw_trial(s, 0, 22).impulse);
}

class RobustnessRuns : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() / ("pedilab-robustness-" + std::to_string(::getpid()) + "-" +
                                        ::testing::UnitTest::GetInstance()->current_test_info()->name());
    fs::remove_all(dir_);
    fs::create_directories(dir_);
  }
  void TearDown() override { fs::remove_all(dir_); }
  fs::path dir_;
};

// robustness.csv without its timing column.
std::string without_timing(const fs::path& file) {
  ResultsTable t = ResultsTable::from_csv(test::read_file(file));
  const std::size_t timing = *t.column("trial_us");
  std::string out;
  for (auto& row : t.rows) {
    row.erase(row.begin() + static_cast<long>(timing));
    for (const auto& c : row) out += c + ",";
    out += "\n";
  }
  return out;
}

TEST_F(RobustnessRuns, RowsAreIdenticalWhateverTheThreadCountAndPairedAcrossPlanners) {
  PEDILAB_SKIP_UNLESS_ROBOT_LAYER_BUILT();  // the trials drive the simulated robot
  const std::string scenario = (test::scenario_folder() / "walk-forward.yaml").string();
  const fs::path file = dir_ / "r.yaml";
  std::ofstream(file) << "name: r\nplanners: [bcr, qp-box]\nscenarios: [" << scenario << "]\nstages: [lipm]\n"
                      << "robustness:\n  trials: 3\n  seed: 5\n  modes: [playback, online]\n"
                      << "  push: {impulse: [0.0, 2.5], duration: 0.1, direction_deg: [0, 360], time: [0.5, 0.9]}\n";
  for (const char* threads : {"1", "2"}) {
    const auto r = test::run_pedilab({"run", file.string(), "--out", (dir_ / threads).string(), "--threads", threads}, "");
    ASSERT_EQ(r.exit_code, 0) << r.err;
  }
  EXPECT_EQ(without_timing(dir_ / "1" / "robustness.csv"), without_timing(dir_ / "2" / "robustness.csv"));
  const ResultsTable t = ResultsTable::from_csv(test::read_file(dir_ / "1" / "robustness.csv"));
  ASSERT_EQ(t.rows.size(), 2u * 2u * 3u);
  for (std::size_t r = 0; r < t.rows.size(); ++r) {  // trial i: the same push for both planners and modes
    EXPECT_EQ(t.text(r, "impulse"), t.text(r % 3, "impulse"));
    EXPECT_EQ(t.text(r, "direction_deg"), t.text(r % 3, "direction_deg"));
  }
  const std::string summary = test::read_file(dir_ / "1" / "robustness_summary.csv");
  EXPECT_THAT(summary, HasSubstr("planner,stabiliser,scenario,mode,trials,falls,fall_rate,ci_low,ci_high"));
  EXPECT_TRUE(fs::exists(dir_ / "1" / "paired.csv"));
}

TEST(RobustnessSection, BadSectionsAreRefusedAtTheirLine) {
  const fs::path dir = fs::temp_directory_path() / ("pedilab-robustness-bad-" + std::to_string(::getpid()));
  fs::create_directories(dir);
  const std::string head = "name: r\nplanners: [bcr]\nscenarios: [" +
                           (test::scenario_folder() / "walk-forward.yaml").string() + "]\nstages: [lipm]\nrobustness:\n";
  const std::pair<std::string, std::string> cases[] = {
      {"  trials: 0\n  modes: [online]\n", ":6: robustness.trials: must be >= 1"},
      {"  trials: 5\n  modes: [onlin]\n", ":7: robustness.modes[0]: must be playback or online"},
      {"  trials: 5\n  modes: [online]\n  push: {impulse: [3, 1]}\n",
       ":8: robustness.push.impulse: must be [lower, upper] with lower <= upper, got [3, 1]"},
      {"  trials: 5\n  modes: [online]\n  perturb: {mass_scal: 0.1}\n", ":8: robustness.perturb.mass_scal: unknown key"},
      {"  trials: 5\n  modes: [online]\n  planners: [mpcc]\n", ":8: robustness.planners[0]: 'mpcc' is not one of"},
      {"  trials: 5\n  modes: [online]\n  estimator: kalman\n", ":8: robustness.estimator: must be simulator or kinematic"},
  };
  for (const auto& [body, message] : cases) {
    const fs::path file = dir / "bad.yaml";
    std::ofstream(file) << head + body;
    try {
      load_experiment(file, default_registries(), {"lipm"});
      ADD_FAILURE() << body;
    } catch (const ConfigError& e) {
      EXPECT_THAT(e.what(), HasSubstr(file.string() + message));
    }
  }
  fs::remove_all(dir);
}

}  // namespace
}  // namespace pedilab

// Driven ensembles: Student's t against tabulated quantiles, the mean's t interval and the paired
// t-test by hand, an ensemble's columns (names, the fall share and its Wilson interval, means over
// the trials that ended standing only, words as counts), the ensemble block read and refused at
// its line, the driven table's bold only where paired tests say a row differs, and a run whose
// rows are the ensemble's, identical whatever the thread count.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <unistd.h>

#include <cmath>
#include <filesystem>
#include <fstream>

#include "experiments/registry/default_registries.hpp"
#include "experiments/run/experiment_spec.hpp"
#include "experiments/run/stages/ensemble_columns.hpp"
#include "reports/report/driven_table.hpp"
#include "reports/report/fall_statistics.hpp"
#include "reports/report/mean_interval.hpp"
#include "reports/report/results_table.hpp"
#include "tests/support/cli_runner.hpp"
#include "tests/support/scenarios.hpp"
#include "tests/support/skip_unless_built.hpp"

namespace pedilab {
namespace {

namespace fs = std::filesystem;
using ::testing::HasSubstr;

// Two-sided 95 % quantiles of Student's t (any table; R's qt(0.975, df)).
TEST(StudentT, QuantilesMatchTheTable) {
  EXPECT_NEAR(student_t_quantile(0.95, 1), 12.706204736, 1e-8);
  EXPECT_NEAR(student_t_quantile(0.95, 2), 4.302652730, 1e-8);
  EXPECT_NEAR(student_t_quantile(0.95, 3), 3.182446305, 1e-8);
  EXPECT_NEAR(student_t_quantile(0.95, 10), 2.228138852, 1e-8);
  EXPECT_NEAR(student_t_quantile(0.95, 30), 2.042272456, 1e-8);
  EXPECT_NEAR(student_t_quantile(0.95, 100), 1.983971519, 1e-8);
  EXPECT_NEAR(student_t_quantile(0.99, 5), 4.032142984, 1e-8);
  // Toward the normal as df grows.
  EXPECT_NEAR(student_t_quantile(0.95, 100000), 1.959963985, 1e-4);
  EXPECT_NEAR(student_t_p_value(2.228138852, 10), 0.05, 1e-9);
  EXPECT_NEAR(student_t_p_value(-12.706204736, 1), 0.05, 1e-9);
  EXPECT_THROW(student_t_quantile(0.95, 0), std::invalid_argument);
  EXPECT_THROW(student_t_quantile(1.0, 3), std::invalid_argument);
}

TEST(MeanInterval, IsTheMeanPlusMinusTTimesTheStandardError) {
  // {1, 2, 3, 4}: mean 2.5, s = sqrt(5 / 3), se = s / 2 = 0.6454972, t(3) = 3.1824463.
  const std::vector<double> v{1, 2, 3, 4};
  const MeanInterval m = mean_interval(v);
  EXPECT_EQ(m.count, 4);
  EXPECT_DOUBLE_EQ(m.mean, 2.5);
  EXPECT_NEAR(m.low, 2.5 - 3.1824463 * 0.6454972, 1e-6);
  EXPECT_NEAR(m.high, 2.5 + 3.1824463 * 0.6454972, 1e-6);
  const std::vector<double> one{7.0};
  EXPECT_DOUBLE_EQ(mean_interval(one).mean, 7.0);  // one value: no spread, no interval
  EXPECT_TRUE(std::isnan(mean_interval(one).low));
  EXPECT_TRUE(std::isnan(mean_interval({}).mean));
}

TEST(PairedTTest, IsTheOneSampleTestOfTheDifferences) {
  // Differences {1, 2, 3}: mean 2, se = 1 / sqrt(3), t = 3.4641 with 2 df: p = 0.074180.
  const std::vector<double> a{2, 4, 6}, b{1, 2, 3};
  EXPECT_NEAR(paired_t_test_p(a, b), 0.0741799, 1e-6);
  EXPECT_DOUBLE_EQ(paired_t_test_p(a, a), 1.0);
  const std::vector<double> shifted{3, 5, 7};
  EXPECT_DOUBLE_EQ(paired_t_test_p(shifted, a), 0.0);  // every pair differs by 1: certain
  EXPECT_THROW(paired_t_test_p(std::vector<double>{1}, std::vector<double>{2}), std::invalid_argument);
}

std::vector<std::string> names(const std::vector<ColumnSpec>& specs) {
  std::vector<std::string> out;
  for (const ColumnSpec& s : specs) out.push_back(s.name);
  return out;
}

EnsembleColumns example_columns() {
  const std::vector<ColumnSpec> specs{{"d.status", "", "how it ended"},
                                      {"d.fell", "count", "1 if it fell"},
                                      {"d.margin", "m", "a margin"},
                                      {"d.wall_us", "us", "wall time"}};
  return EnsembleColumns("d.", specs, {CellKind::Word, CellKind::TrialOutcome, CellKind::Number, CellKind::Number});
}

TEST(EnsembleColumns, AreNamedFromTheStagesRowsWithTheTimingSuffixLast) {
  EXPECT_EQ(names(example_columns().specs()),
            (std::vector<std::string>{"d.trials", "d.completed", "d.fall_rate", "d.fall_rate_ci_low",
                                      "d.fall_rate_ci_high", "d.standing_by_trial", "d.status", "d.margin",
                                      "d.margin_ci_low", "d.margin_ci_high", "d.wall_us", "d.wall_ci_low_us",
                                      "d.wall_ci_high_us"}));
  EXPECT_THAT(example_columns().specs()[7].meaning, HasSubstr("mean over the trials that ended standing"));
  EXPECT_EQ(example_columns().specs()[7].unit, "m");
}

TEST(EnsembleColumns, CountFallsAndAverageOnlyTheTrialsThatEndedStanding) {
  const EnsembleColumns columns = example_columns();
  const std::vector<std::vector<Cell>> trials{{std::string("completed"), 0.0, 1.0, 10.0},
                                              {std::string("fell"), 1.0, -5.0, 20.0},
                                              {std::string("completed"), 0.0, 3.0, 30.0},
                                              {std::string("completed"), 0.0, Cell(), 40.0}};  // unmeasured margin
  std::vector<Cell> out(columns.specs().size());
  columns.fill(trials, {true, false, true, true}, out);
  EXPECT_EQ(std::get<double>(out[0]), 4.0);
  EXPECT_EQ(std::get<double>(out[1]), 3.0);
  EXPECT_DOUBLE_EQ(std::get<double>(out[2]), 0.25);
  const auto [low, high] = wilson_interval(1, 4);
  EXPECT_DOUBLE_EQ(std::get<double>(out[3]), low);
  EXPECT_DOUBLE_EQ(std::get<double>(out[4]), high);
  EXPECT_EQ(std::get<std::string>(out[5]), "SFSS");
  EXPECT_EQ(std::get<std::string>(out[6]), "completed: 3; fell: 1");
  EXPECT_DOUBLE_EQ(std::get<double>(out[7]), 2.0);  // (1 + 3) / 2: the fallen trial's -5 and the empty cell left out
  const double half = student_t_quantile(0.95, 1) * std::sqrt(2.0) / std::sqrt(2.0);  // s = sqrt(2), n = 2
  EXPECT_NEAR(std::get<double>(out[8]), 2.0 - half, 1e-12);
  EXPECT_NEAR(std::get<double>(out[9]), 2.0 + half, 1e-12);
  EXPECT_DOUBLE_EQ(std::get<double>(out[10]), (10.0 + 30.0 + 40.0) / 3.0);
  // One trial standing: its mean, no interval (empty cells, never NaN).
  std::vector<Cell> alone(columns.specs().size());
  columns.fill({trials[0], trials[1]}, {true, false}, alone);
  EXPECT_DOUBLE_EQ(std::get<double>(alone[7]), 1.0);
  EXPECT_TRUE(std::holds_alternative<std::monostate>(alone[8]));
  // A NaN a standing trial measured is not hidden: the mean is NaN (results.csv's "nan").
  std::vector<Cell> with_nan(columns.specs().size());
  columns.fill({trials[0], {std::string("completed"), 0.0, std::nan(""), 10.0}}, {true, true}, with_nan);
  EXPECT_TRUE(std::isnan(std::get<double>(with_nan[7])));
  // None standing: no mean.
  std::vector<Cell> none(columns.specs().size());
  columns.fill({trials[1]}, {false}, none);
  EXPECT_DOUBLE_EQ(std::get<double>(none[2]), 1.0);
  EXPECT_TRUE(std::holds_alternative<std::monostate>(none[7]));
}

fs::path scratch(const std::string& name) {
  const fs::path dir = fs::temp_directory_path() / ("pedilab-ensemble-" + std::to_string(::getpid()) + "-" + name);
  fs::remove_all(dir);
  fs::create_directories(dir);
  return dir;
}

std::string head(const std::string& stages) {
  return "name: e\nplanners: [bcr]\nscenarios: [" + (test::scenario_folder() / "walk-forward.yaml").string() +
         "]\nstages: [" + stages + "]\nensemble:\n";
}

TEST(EnsembleBlock, IsReadWithTheTrialDistributionsKeys) {
  const fs::path dir = scratch("keys");
  const fs::path file = dir / "e.yaml";
  std::ofstream(file) << head("lipm, drive")
                      << "  trials: 12\n  seed: 4\n  estimator: kinematic\n  push: {impulse: [0, 2], time: 0.5}\n"
                      << "  perturb: {mass_scale: 0.05, ft_noise: {force: 1}}\n";
  const ExperimentSpec spec = load_experiment(file, default_registries(), {"lipm", "drive"});
  ASSERT_TRUE(spec.ensemble);
  EXPECT_EQ(spec.ensemble->trials, 12);
  EXPECT_EQ(spec.ensemble->seed, 4u);
  EXPECT_EQ(spec.ensemble->estimator, "kinematic");
  EXPECT_EQ(spec.ensemble->push.impulse, (UniformRange{0.0, 2.0}));
  EXPECT_EQ(spec.ensemble->push.time_share, (UniformRange{0.5, 0.5}));
  EXPECT_DOUBLE_EQ(spec.ensemble->perturb.mass_scale, 0.05);
  EXPECT_DOUBLE_EQ(spec.ensemble->perturb.force_noise, 1.0);
  fs::remove_all(dir);
}

TEST(EnsembleBlock, BadBlocksAreRefusedAtTheirLine) {
  const fs::path dir = scratch("bad");
  const std::pair<std::string, std::string> cases[] = {
      {"  trials: 1\n", ":6: ensemble.trials: must be within [2, 100000]"},
      {"  trials: 4\n  modes: [online]\n", ":7: ensemble.modes: unknown key"},
      {"  trials: 4\n  push: {impulse: [3, 1]}\n",
       ":7: ensemble.push.impulse: must be [lower, upper] with lower <= upper, got [3, 1]"},
      {"  trials: 4\n  perturb: {mass_scale: 2}\n", ":7: ensemble.perturb.mass_scale: must lie within [0, 0.9], got 2"},
      {"  seed: 3\n", ":6: ensemble.trials: missing"},
  };
  for (const auto& [body, message] : cases) {
    const fs::path file = dir / "bad.yaml";
    std::ofstream(file) << head("lipm, drive") + body;
    try {
      load_experiment(file, default_registries(), {"lipm", "drive"});
      ADD_FAILURE() << body;
    } catch (const ConfigError& e) {
      EXPECT_THAT(e.what(), HasSubstr(file.string() + message));
    }
  }
  const fs::path file = dir / "plan-only.yaml";
  std::ofstream(file) << head("lipm") + "  trials: 4\n";
  try {
    load_experiment(file, default_registries(), {"lipm"});
    ADD_FAILURE() << "an ensemble without a drive stage";
  } catch (const ConfigError& e) {
    EXPECT_THAT(e.what(), HasSubstr(":6: ensemble: no drive stage (drive, drive-online) to run as trials"));
  }
  fs::remove_all(dir);
}

// Three variants on two points with eight trials each: a never falls, b falls in every trial, c
// in one. a differs from b (McNemar on 16 discordant pairs: p = 3e-5) but not from c (1 pair).
ResultsTable driven_ensemble(const std::string& c_standing) {
  ResultsTable t;
  t.header = {"planner", "family", "stabiliser", "scenario", "variation", "drive.trials", "drive.completed",
              "drive.standing_by_trial", "drive.com_error_rms", "drive.com_error_rms_ci_low",
              "drive.com_error_rms_ci_high"};
  const auto row = [](std::string p, std::string scenario, std::string standing, std::string mean) {
    const int completed = static_cast<int>(std::count(standing.begin(), standing.end(), 'S'));
    return std::vector<std::string>{p, "x", "none", scenario, "base", "8", std::to_string(completed), standing, mean,
                                    completed >= 2 ? mean : "", completed >= 2 ? mean : ""};
  };
  t.rows = {row("a", "w", "SSSSSSSS", "0.002"), row("a", "s", "SSSSSSSS", "0.003"),
            row("b", "w", "FFFFFFFF", ""),      row("b", "s", "FFFFFFFF", ""),
            row("c", "w", c_standing, "0.004"), row("c", "s", "SSSSSSSS", "0.006")};
  return t;
}

TEST(DrivenTable, BoldsTheBestOnlyWherePairedTestsSayItDiffersFromEveryRow) {
  const HeadlineTable close = make_driven_table(driven_ensemble("SSSSSSSF"));
  ASSERT_EQ(close.rows.size(), 3u);
  EXPECT_EQ(close.header[1], "drive: did not end standing [% of drives, 95 % Wilson]");
  const auto [low, high] = wilson_interval(0, 16);
  EXPECT_EQ(close.rows[0][1], fmt::format("0 [0, {:.3g}] of 16", 100.0 * high));
  (void)low;
  EXPECT_EQ(close.rows[1][1].substr(0, 3), "100");
  EXPECT_EQ(close.rows[0][1].find("**"), std::string::npos);  // a vs c: one discordant pair
  const HeadlineTable apart = make_driven_table(driven_ensemble("SSSSSSSS"));
  // a and c tie at 0 %: the first is the best but cannot differ from its equal.
  EXPECT_EQ(apart.rows[0][1].find("**"), std::string::npos);
  // The COM error means: a's (2.5 mm) the least, but two points are too few for a paired t-test to tell it
  // from c's (5 mm) at 5 % (differences 2 and 3 mm: p = 0.205).
  EXPECT_EQ(close.header[2], "drive: COM tracking error RMS [mm, mean, 95 % CI]");
  EXPECT_EQ(close.rows[0][2].substr(0, 3), "2.5");
  EXPECT_EQ(close.rows[0][2].find("**"), std::string::npos);
  EXPECT_EQ(close.rows[1][2], "n/a");  // b never ended standing: no mean
}

TEST(DrivenTable, IsEmptyWithoutADriveStage) {
  ResultsTable t;
  t.header = {"planner", "family", "scenario", "lipm.zmp_margin_min"};
  t.rows = {{"bcr", "paper", "w", "0.01"}};
  EXPECT_TRUE(make_driven_table(t).rows.empty());
}

// results.csv without its timing columns.
std::string without_timing(const fs::path& file) {
  const ResultsTable t = ResultsTable::from_csv(test::read_file(file));
  std::string out;
  for (const auto& row : t.rows) {
    for (std::size_t c = 0; c < row.size(); ++c) {
      if (!t.header[c].ends_with("_us")) out += row[c] + ",";
    }
    out += "\n";
  }
  return out;
}

TEST(EnsembleRuns, RowsAreTheEnsemblesAndIdenticalWhateverTheThreadCount) {
  PEDILAB_SKIP_UNLESS_ROBOT_LAYER_BUILT();  // the trials drive the simulated robot
  const fs::path dir = scratch("run");
  const fs::path file = dir / "e.yaml";
  std::ofstream(file) << "name: e\nplanners: [bcr, dcm]\nscenarios: ["
                      << (test::scenario_folder() / "walk-forward.yaml").string()
                      << "]\nstages: [lipm, drive-online]\nensemble:\n  trials: 3\n  seed: 2\n"
                      << "  push: {impulse: [0, 6], duration: 0.1, time: [0.4, 0.6]}\n";
  for (const char* threads : {"1", "2"}) {
    const auto r = test::run_pedilab({"run", file.string(), "--out", (dir / threads).string(), "--threads", threads}, "");
    ASSERT_EQ(r.exit_code, 0) << r.err;
  }
  EXPECT_EQ(without_timing(dir / "1" / "results.csv"), without_timing(dir / "2" / "results.csv"));
  const ResultsTable t = ResultsTable::from_csv(test::read_file(dir / "1" / "results.csv"));
  ASSERT_EQ(t.rows.size(), 2u);
  EXPECT_FALSE(t.column("drive_online.fell"));  // an ensemble's outcome is its fall rate
  for (std::size_t r = 0; r < t.rows.size(); ++r) {
    EXPECT_EQ(t.text(r, "drive_online.trials"), "3");
    const std::string standing = t.text(r, "drive_online.standing_by_trial");
    ASSERT_EQ(standing.size(), 3u);
    const auto completed = std::count(standing.begin(), standing.end(), 'S');
    EXPECT_EQ(*t.number(r, "drive_online.completed"), static_cast<double>(completed));
    EXPECT_DOUBLE_EQ(*t.number(r, "drive_online.fall_rate"), (3.0 - static_cast<double>(completed)) / 3.0);
    EXPECT_TRUE(t.column("drive_online.wall_ci_low_us"));
  }
  const std::string columns = test::read_file(dir / "1" / "columns.json");
  EXPECT_THAT(columns, HasSubstr("mean over the trials that ended standing"));
  EXPECT_THAT(test::read_file(dir / "1" / "report.md"), HasSubstr("## The driven robot"));
  fs::remove_all(dir);
}

}  // namespace
}  // namespace pedilab

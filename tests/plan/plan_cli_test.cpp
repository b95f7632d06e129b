// `pedilab plan` through the real executable: the files, their columns, the sampling, seams,
// determinism, replacing a previous result, and refused options.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <sstream>

#include <nlohmann/json.hpp>

#include "tests/support/cli_runner.hpp"
#include "tests/support/scenarios.hpp"
#include "tests/support/skip_unless_built.hpp"

namespace pedilab {
namespace {

namespace fs = std::filesystem;

struct Csv {
  std::vector<std::string> header;
  std::vector<std::vector<std::string>> rows;
  std::size_t column(const std::string& name) const {
    for (std::size_t i = 0; i < header.size(); ++i) {
      if (header[i] == name) return i;
    }
    ADD_FAILURE() << "no column " << name;
    return 0;
  }
  double number(std::size_t row, const std::string& name) const { return std::stod(rows[row][column(name)]); }
};

Csv read_csv(const fs::path& p) {
  Csv csv;
  std::stringstream in(test::read_file(p));
  std::string line;
  auto split = [](const std::string& l) {
    std::vector<std::string> fields;
    std::stringstream ss(l);
    std::string f;
    while (std::getline(ss, f, ',')) fields.push_back(f);
    return fields;
  };
  std::getline(in, line);
  csv.header = split(line);
  while (std::getline(in, line)) csv.rows.push_back(split(line));
  return csv;
}

class PlanCli : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() / ("pedilab-plan-cli-" + std::to_string(::getpid()));
    fs::remove_all(dir_);
    fs::create_directories(dir_);
  }
  void TearDown() override { fs::remove_all(dir_); }
  test::CliResult plan(const fs::path& out, std::vector<std::string> extra = {}) {
    std::vector<std::string> args{"plan", (test::scenario_folder() / "walk-forward.yaml").string(),
                                  "--planner", "bcr", "--out", out.string()};
    args.insert(args.end(), extra.begin(), extra.end());
    return test::run_pedilab(args, "");
  }
  fs::path dir_;
};

TEST_F(PlanCli, WritesTheTablesMetricsAndPlots) {
  const fs::path out = dir_ / "walk";
  const auto r = plan(out);
  ASSERT_EQ(r.exit_code, 0) << r.err;
  for (const char* f : {"trajectory.csv", "intervals.csv", "metrics.json", "plots/fig6_time.png",
                        "plots/fig12c_xy.png"}) {
    EXPECT_TRUE(fs::exists(out / f)) << f;
  }
  const Csv t = read_csv(out / "trajectory.csv");
  const std::vector<std::string> required{"t", "com_x", "com_y", "com_z", "com_vx", "com_vy", "zmp_x",
                                          "zmp_y", "lfoot_x", "lfoot_y", "lfoot_z", "rfoot_x",
                                          "rfoot_y", "rfoot_z"};
  for (const auto& c : required) t.column(c);
  const Csv k = read_csv(out / "intervals.csv");
  for (const char* c : {"k", "t0", "T", "foot", "omega", "beta", "Ts", "x.xG0", "y.vT", "x.dvT", "status"}) {
    k.column(c);
  }
  const Scenario s = test::shipped_scenario("walk-forward");
  ASSERT_EQ(k.rows.size(), s.steps.size());
  const auto metrics = nlohmann::json::parse(test::read_file(out / "metrics.json"));
  for (const char* key : {"x", "y", "com_goal_gap_max", "lipm_zmp_margin_min", "lipm_zmp_margin_p5",
                          "lipm_zmp_violation_time", "lipm_zmp_violation_integral", "swing_touchdown_speed_max",
                          "all_solved", "plan_time_us", "lift_off_fallbacks"}) {
    EXPECT_TRUE(metrics.contains(key)) << key;
  }
  for (const char* key : {"zmp_seam_jump_max", "com_acceleration_seam_jump_max", "com_jerk_rms", "dcm_goal_gap_max"}) {
    EXPECT_TRUE(metrics["x"].contains(key)) << key;
  }
  EXPECT_TRUE(metrics["y"]["zmp_end_gap_max"].contains("step"));
  EXPECT_TRUE(metrics["y"]["relaxed_zmp_end_gap_max"].contains("stay"));
}

TEST_F(PlanCli, SamplesEveryDtAndEveryIntervalBoundaryWithTheNextZmpAtSeams) {
  const fs::path out = dir_ / "walk";
  ASSERT_EQ(plan(out, {"--dt", "0.01", "--no-plots"}).exit_code, 0);
  const Csv t = read_csv(out / "trajectory.csv");
  const Csv k = read_csv(out / "intervals.csv");
  // Every interval start appears once, carried by the interval that starts there.
  for (std::size_t i = 0; i < k.rows.size(); ++i) {
    const double t0 = k.number(i, "t0");
    int rows_at_t0 = 0;
    for (std::size_t r = 0; r < t.rows.size(); ++r) {
      if (std::abs(t.number(r, "t") - t0) < 1e-12) {
        ++rows_at_t0;
        EXPECT_EQ(static_cast<std::size_t>(t.number(r, "interval")), i);
        EXPECT_NEAR(t.number(r, "zmp_x"), k.number(i, "x.xZ0"), 1e-12);
        EXPECT_NEAR(t.number(r, "zmp_y"), k.number(i, "y.xZ0"), 1e-12);
      }
    }
    EXPECT_EQ(rows_at_t0, 1) << "interval " << i;
  }
  // Spacing: at most dt, and the last row is the end of the last interval.
  for (std::size_t r = 1; r < t.rows.size(); ++r) {
    const double step = t.number(r, "t") - t.number(r - 1, "t");
    EXPECT_GT(step, 0.0);
    EXPECT_LE(step, 0.01 + 1e-12);
  }
  const std::size_t last = k.rows.size() - 1;
  EXPECT_NEAR(t.number(t.rows.size() - 1, "t"), k.number(last, "t0") + k.number(last, "T"), 1e-12);
  EXPECT_NEAR(t.number(t.rows.size() - 1, "com_x"), k.number(last, "x.xGT"), 1e-12);
}

TEST_F(PlanCli, IsDeterministicAndReplacesAPreviousResult) {
  const fs::path a = dir_ / "a";
  const fs::path b = dir_ / "b";
  ASSERT_EQ(plan(a, {"--no-plots"}).exit_code, 0);
  ASSERT_EQ(plan(b, {"--no-plots"}).exit_code, 0);
  EXPECT_EQ(test::read_file(a / "trajectory.csv"), test::read_file(b / "trajectory.csv"));
  // Rerunning into an existing folder replaces it whole.
  { std::ofstream(a / "stale.txt") << "old"; }
  ASSERT_EQ(plan(a, {"--no-plots"}).exit_code, 0);
  EXPECT_FALSE(fs::exists(a / "stale.txt"));
  EXPECT_EQ(test::read_file(a / "trajectory.csv"), test::read_file(b / "trajectory.csv"));
  std::size_t entries = 0;
  for (const auto& e : fs::directory_iterator(dir_)) entries += e.is_directory() ? 1 : 0;
  EXPECT_EQ(entries, 2u) << "staging folders left behind";
}

TEST_F(PlanCli, RefusesBadOptionsWithoutWriting) {
  const fs::path out = dir_ / "x";
  auto r = plan(out, {"--dt", "0"});
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("--dt"), std::string::npos);
  r = test::run_pedilab({"plan", (test::scenario_folder() / "walk-forward.yaml").string(), "--planner",
                         "nope", "--out", out.string()}, "");
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("unknown planner 'nope'"), std::string::npos);
  EXPECT_FALSE(fs::exists(out));
}

// An unsolved plan is written whole (metrics.json says all_solved: false, intervals.csv why) and
// the command fails with one line naming the interval and the reason: a diverged plan (mpc with
// ZMP tracking at its range's end, the COM metres away) and an infeasible one (qp-box's widest
// margin on UT-mu2's sole). Neither is checked whole-body.
TEST_F(PlanCli, AnUnsolvedPlanIsWrittenButFails) {
  struct Unsolved {
    std::string planner, option, status, reason;
  };
  for (const Unsolved& u : {Unsolved{"mpc", "weights.zmp=300000", "diverged", "diverged: the COM "},
                            Unsolved{"qp-box", "margin=0.025", "infeasible", "no ZMP ends meet the support boxes"}}) {
    const fs::path out = dir_ / u.planner;
    const auto r = test::run_pedilab({"plan", (test::scenario_folder() / "walk-forward.yaml").string(), "--planner",
                                      u.planner, "--option", u.option, "--out", out.string(), "--no-plots"}, "");
    EXPECT_EQ(r.exit_code, 1) << u.planner;
    EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << r.err;
    EXPECT_NE(r.err.find("pedilab plan: unsolved: steps["), std::string::npos) << r.err;
    EXPECT_NE(r.err.find(u.reason), std::string::npos) << r.err;
    const auto metrics = nlohmann::json::parse(test::read_file(out / "metrics.json"));
    EXPECT_EQ(metrics["all_solved"], false);
    EXPECT_FALSE(metrics["unsolved_intervals"].empty());
    const Csv k = read_csv(out / "intervals.csv");
    const int first = metrics["unsolved_intervals"][0];
    EXPECT_EQ(k.rows[static_cast<std::size_t>(first)][k.column("status")], u.status);
  }
  if (robot_layer_unbuilt_reason()) return;
  const fs::path out = dir_ / "whole-body";
  const auto r = test::run_pedilab({"plan", (test::scenario_folder() / "walk-forward.yaml").string(), "--planner",
                                    "mpc", "--option", "weights.zmp=300000", "--whole-body", "--out", out.string(),
                                    "--no-plots"}, "");
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_NE(r.err.find("no whole-body check"), std::string::npos) << r.err;
  EXPECT_FALSE(fs::exists(out / "joints.csv"));
  EXPECT_FALSE(nlohmann::json::parse(test::read_file(out / "metrics.json")).contains("whole_body"));
}

}  // namespace
}  // namespace pedilab

// `pedilab drive` and the experiment runner's drive stage through the real executable: the files
// and their columns, metrics.json (the checker's "fell" boolean, the playback / online
// comparison), refused options (exit 2, naming the option, nothing written), and `pedilab run`
// with the drive stage on two threads: the columns, and identical results (timings apart) twice.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <sstream>

#include <nlohmann/json.hpp>

#include "experiments/run/stage.hpp"
#include "reports/report/results_table.hpp"
#include "tests/support/cli_runner.hpp"
#include "tests/support/scenarios.hpp"

namespace pedilab {
namespace {

namespace fs = std::filesystem;

class DriveCli : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() / ("pedilab-drive-cli-" + std::to_string(::getpid()) + "-" +
                                        ::testing::UnitTest::GetInstance()->current_test_info()->name());
    fs::remove_all(dir_);
    fs::create_directories(dir_);
  }
  void TearDown() override { fs::remove_all(dir_); }
  static std::string scenario(const char* name) { return (test::scenario_folder() / (std::string(name) + ".yaml")).string(); }
  fs::path dir_;
};

std::vector<std::string> split(const std::string& line) {
  std::vector<std::string> out;
  std::stringstream ss(line);
  std::string cell;
  while (std::getline(ss, cell, ',')) out.push_back(cell);
  return out;
}

// A lateral push of 1.5 N s at t = 1.0 s stops the open-loop online walk by the IK (docs/commands.md
// "pedilab drive"): the outputs are written, the exit status is 1 with one line saying why.
TEST_F(DriveCli, ARunStoppedByTheIkFailsWithItsOutputsWritten) {
  const fs::path out = dir_ / "stopped";
  const auto r = test::run_pedilab({"drive", scenario("walk-forward"), "--planner", "bcr", "--mode", "online",
                                    "--push", "1.0,0,15,0.1", "--no-plots", "--out", out.string()},
                                   "");
  EXPECT_EQ(r.exit_code, 1) << r.err;
  EXPECT_NE(r.err.find("pedilab drive: the run ended early (ik_failed): t = "), std::string::npos) << r.err;
  const nlohmann::json m = nlohmann::json::parse(test::read_file(out / "metrics.json"));
  EXPECT_EQ(m["end"], "ik_failed");
  EXPECT_TRUE(fs::is_regular_file(out / "sim.csv"));
}

// A robot with several problems is refused before any work with all of them, one stderr line
// each, every line naming the command, the file, its line and key.
TEST_F(DriveCli, ARefusedRobotGetsALinePerProblem) {
  const fs::path models = fs::path(PEDILAB_SOURCE_DIR) / "models" / "ut-mu2";
  std::string yaml = test::read_file(models / "robot.yaml");
  const auto replace = [&](const std::string& from, const std::string& to) {
    const auto at = yaml.find(from);
    ASSERT_NE(at, std::string::npos) << from;
    yaml.replace(at, from.size(), to);
  };
  replace("model: ut-mu2.xml", "model: " + (models / "ut-mu2.xml").string());
  replace("left_knee_flexion: 45", "left_knee_flexoin: 45");
  replace("held_joints: [left_shoulder_flexion", "held_joints: [left_shoulder_flexoin");
  const fs::path robot = dir_ / "robot.yaml";
  std::ofstream(robot) << yaml;
  const fs::path out = dir_ / "never";
  const auto r = test::run_pedilab({"drive", scenario("walk-forward"), "--robot", robot.string(), "--out", out.string()}, "");
  EXPECT_EQ(r.exit_code, 2) << r.err;
  std::vector<std::string> lines;
  std::stringstream err(r.err);
  for (std::string line; std::getline(err, line);) lines.push_back(line);
  ASSERT_EQ(lines.size(), 2u) << r.err;
  for (const std::string& line : lines) EXPECT_EQ(line.rfind("pedilab drive: --robot: " + robot.string() + ":", 0), 0u) << line;
  EXPECT_NE(r.err.find("nominal_posture_deg.left_knee_flexoin: no joint 'left_knee_flexoin'"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("held_joints.left_shoulder_flexoin: no joint 'left_shoulder_flexoin'"), std::string::npos) << r.err;
  EXPECT_FALSE(fs::exists(out));
}

TEST_F(DriveCli, WritesSimulationMetricsComparisonAndPlots) {
  const fs::path out = dir_ / "online";
  const auto r = test::run_pedilab({"drive", scenario("walk-forward"), "--planner", "bcr", "--mode", "online",
                                    "--estimator", "kinematic", "--push", "0.6,0,10,0.1", "--out", out.string()},
                                   "");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_NE(r.out.find("drove walk-forward with bcr (online)"), std::string::npos) << r.out;
  for (const char* f : {"sim.csv", "intervals.csv", "metrics.json", "plots/drive_zmp.png", "plots/drive_com.png"}) {
    EXPECT_TRUE(fs::is_regular_file(out / f)) << f;
  }
  const nlohmann::json m = nlohmann::json::parse(test::read_file(out / "metrics.json"));
  ASSERT_TRUE(m["fell"].is_boolean());
  EXPECT_EQ(m["mode"], "online");
  EXPECT_EQ(m["estimator"], "kinematic") << "what fed the replanning";
  EXPECT_EQ(m["estimator_velocity_cutoff_hz"], 20.0);
  EXPECT_EQ(m["driver"]["stiffness"], 3000.0) << "the robot's driver settings (robot.yaml)";
  EXPECT_EQ(m["driver"]["friction"], 0.9);
  // Where each setting came from: UT-mu2's robot.yaml states them all.
  for (const char* key : {"friction", "torsional_friction", "contact_time_constant", "timestep", "substeps"}) {
    EXPECT_EQ(m["driver"]["sources"][key], "robot.yaml") << key;
  }
  EXPECT_EQ(m["driver"]["joint_servos"]["left_knee_flexion"]["gains_source"], "robot.yaml");
  EXPECT_EQ(m["driver"]["joint_servos"]["left_knee_flexion"]["torque_limit_source"], "ctrlrange");
  EXPECT_TRUE(m["driver"]["notes"].empty());
  EXPECT_EQ(m["torque_peaks"]["left_knee_flexion"]["limit"], 4.8);
  EXPECT_TRUE(m["torque_ratio_max_limit_source"].is_string());
  EXPECT_EQ(m["pushes"].size(), 1u);
  EXPECT_EQ(m["ik"]["near_misses"], 0) << "open loop: no stabiliser's target to fall short of";
  EXPECT_TRUE(m["ik"]["trunk_yielded_solves"].is_number_integer());
  for (const char* mode : {"playback", "online"}) {
    ASSERT_TRUE(m["comparison"].contains(mode)) << mode;
    for (const char* key : {"fell", "zmp_error_max", "zmp_error_rms", "zmp_margin_p5", "zmp_violation_time",
                            "zmp_violation_integral", "com_error_max", "com_error_rms", "foot_slip_max",
                            "torque_ratio_max", "final_com_error"}) {
      EXPECT_TRUE(m["comparison"][mode].contains(key)) << mode << "." << key;
    }
  }
  EXPECT_EQ(m["comparison"]["online"]["zmp_error_rms"], m["zmp_error_rms"]) << "the top level is the chosen mode";
  EXPECT_EQ(m["torque_peaks"].size(), 20u);
  EXPECT_GT(m["intervals"].size(), 0u);
  EXPECT_GT(m["timing"]["real_time_factor"].get<double>(), 0.0);

  std::ifstream sim(out / "sim.csv");
  std::string line;
  std::getline(sim, line);
  const std::vector<std::string> header = split(line);
  ASSERT_GE(header.size(), 27u);
  EXPECT_EQ(header[0], "t");
  EXPECT_EQ(header[19], "zmp_x");
  EXPECT_EQ(header.back(), "tau_right_ankle_abduction");
  std::size_t rows = 0;
  double last_t = 0.0;
  while (std::getline(sim, line)) {
    const std::vector<std::string> cells = split(line);
    ASSERT_EQ(cells.size(), header.size()) << line;
    const double t = std::stod(cells[0]);
    ASSERT_GT(t, last_t);
    last_t = t;
    ++rows;
  }
  EXPECT_NEAR(last_t, m["end_time"].get<double>(), 1e-12);
  EXPECT_EQ(rows, static_cast<std::size_t>(std::lround(last_t / 1e-3))) << "one row per 1 ms control step";
}

TEST_F(DriveCli, PlaybackIsThePapersExperimentAndTheCheckerReadsIt) {
  const fs::path out = dir_ / "playback";
  const auto r = test::run_pedilab({"drive", scenario("walk-forward"), "--planner", "bcr", "--mode", "playback",
                                    "--no-plots", "--out", out.string()},
                                   "");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const nlohmann::json m = nlohmann::json::parse(test::read_file(out / "metrics.json"));
  ASSERT_TRUE(m["fell"].is_boolean());
  EXPECT_FALSE(m["fell"].get<bool>()) << "the paper's result";
  EXPECT_EQ(m["end"], "completed");
  EXPECT_EQ(m["estimator"], "simulator") << "the default";
  EXPECT_TRUE(fs::is_regular_file(out / "sim.csv"));
  EXPECT_FALSE(fs::exists(out / "plots"));
}

TEST_F(DriveCli, RefusesBadOptionsNamingThemAndWritesNothing) {
  const fs::path out = dir_ / "refused";
  const auto refused = [&](std::vector<std::string> extra, const std::string& named) {
    std::vector<std::string> args{"drive", scenario("walk-forward"), "--out", out.string()};
    args.insert(args.end(), extra.begin(), extra.end());
    const auto r = test::run_pedilab(args, "");
    EXPECT_EQ(r.exit_code, 2) << named << ": " << r.err;
    EXPECT_NE(r.err.find(named), std::string::npos) << r.err;
    EXPECT_FALSE(fs::exists(out)) << named;
  };
  refused({"--mode", "sideways"}, "--mode");
  refused({"--estimator", "oracle"}, "--estimator");
  refused({"--push", "1,2,3"}, "--push");
  refused({"--push", "1,2,x,0.1"}, "--push");
  refused({"--push", "1,2,3,0"}, "--push");
  refused({"--planner", "nope"}, "--planner");
  refused({"--mode", "online", "--replan-every", "-0.01"}, "--replan-every: must be 'boundary' or seconds >= 0");
  refused({"--mode", "online", "--replan-every", "often"}, "--replan-every: must be 'boundary' or seconds >= 0");
  refused({"--replan-every", "0"}, "--replan-every: playback drives plans made beforehand");
  const auto missing = test::run_pedilab({"drive", (dir_ / "none.yaml").string(), "--out", out.string()}, "");
  EXPECT_EQ(missing.exit_code, 2) << missing.err;
  EXPECT_FALSE(fs::exists(out));
}

// results.csv without its timing columns (names ending in _us): what must be identical.
std::string without_timings(const fs::path& results) {
  const ResultsTable t = ResultsTable::from_csv(test::read_file(results));
  std::string out;
  const auto line = [&](const std::vector<std::string>& cells) {
    for (std::size_t i = 0; i < cells.size(); ++i) {
      if (!t.header[i].ends_with("_us")) out += cells[i] + ",";
    }
    out += "\n";
  };
  line(t.header);
  for (const auto& row : t.rows) line(row);
  return out;
}

TEST_F(DriveCli, TheDriveStageRunsInParallelThreadsAndIsDeterministic) {
  const fs::path file = dir_ / "drive.yaml";
  std::ofstream(file) << "name: drive\nplanners: [bcr, qp-ldlt]\nscenarios: [" << scenario("walk-forward") << ", "
                      << scenario("start-stop") << "]\nstages: [lipm, drive]\nthreads: 2\n";
  std::string first;
  for (const char* name : {"a", "b"}) {
    const fs::path out = dir_ / name;
    const auto r = test::run_pedilab({"run", file.string(), "--out", out.string()}, "");
    ASSERT_EQ(r.exit_code, 0) << r.err;
    const ResultsTable t = ResultsTable::from_csv(test::read_file(out / "results.csv"));
    const auto column = [&](const std::string& c) {
      for (std::size_t i = 0; i < t.header.size(); ++i) {
        if (t.header[i] == c) return i;
      }
      ADD_FAILURE() << "no column " << c;
      return std::size_t{0};
    };
    for (const char* c : {"drive.status", "drive.fell", "drive.fall_time", "drive.fall_cause", "drive.zmp_error_max",
                          "drive.zmp_error_rms", "drive.zmp_margin_min", "drive.zmp_margin_p5",
                          "drive.zmp_violation_time", "drive.zmp_violation_integral", "drive.com_error_max",
                          "drive.com_error_rms", "drive.foot_slip_max", "drive.torque_ratio_max", "drive.wall_us"}) {
      column(c);
    }
    ASSERT_EQ(t.rows.size(), 4u);
    for (const auto& row : t.rows) {
      if (row[column("planner")] == "bcr") {
        EXPECT_EQ(row[column("drive.fell")], "0") << row[column("scenario")];
        EXPECT_EQ(row[column("drive.status")], "completed");
      }
      EXPECT_FALSE(row[column("drive.zmp_error_rms")].empty());
    }
    const std::string now = without_timings(out / "results.csv");
    if (first.empty()) {
      first = now;
    } else {
      EXPECT_EQ(now, first) << "identical inputs, identical results apart from timings";
    }
  }
}

TEST_F(DriveCli, TheTickStageTimesEveryControlTickAndReportsTheDistribution) {
  const fs::path file = dir_ / "tick.yaml";
  std::ofstream(file) << "name: tick\nplanners: [bcr]\nscenarios: [" << scenario("walk-forward")
                      << "]\nstages: [lipm, tick]\nthreads: 1\n";
  const fs::path out = dir_ / "tick";
  const auto r = test::run_pedilab({"run", file.string(), "--out", out.string()}, "");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const ResultsTable t = ResultsTable::from_csv(test::read_file(out / "results.csv"));
  ASSERT_EQ(t.rows.size(), 1u);
  EXPECT_EQ(t.text(0, "tick.status"), "completed");
  EXPECT_EQ(t.number(0, "tick.ticks"), 2600.0) << "one tick per control period of the 2.6 s walk";
  const double p50 = t.number(0, "tick.p50_us").value_or(-1.0);
  EXPECT_GT(p50, 0.0);
  EXPECT_LE(p50, t.number(0, "tick.p99_us").value_or(-1.0));
  EXPECT_LE(t.number(0, "tick.p99_us").value_or(-1.0), t.number(0, "tick.p999_us").value_or(-1.0));
  EXPECT_LE(t.number(0, "tick.p999_us").value_or(-1.0), t.number(0, "tick.max_us").value_or(-1.0));
  // Planning ahead starts each interval from the prediction: off the measured state by the
  // tracking error, millimetres, not zero and not a fall.
  const double prediction = t.number(0, "tick.ahead_prediction_error").value_or(-1.0);
  EXPECT_GT(prediction, 1e-5);
  EXPECT_LT(prediction, 0.05);
  EXPECT_TRUE(is_timing_column("tick.deadline_misses"));
  const std::string report = test::read_file(out / "report.md");
  EXPECT_NE(report.find("Control tick latency"), std::string::npos);
  EXPECT_TRUE(fs::exists(out / "figures" / "tick" / "tick_quantiles.png"));
}

}  // namespace
}  // namespace pedilab

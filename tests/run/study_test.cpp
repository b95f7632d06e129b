// Tuning studies: the Sobol generator, candidates within their bounds, the train/test split (the
// search never evaluates a test scenario), a resumed study equal to an uninterrupted one, every
// method deterministic for its seed, and bad study sections refused at their line.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <map>
#include <set>

#include "experiments/registry/default_registries.hpp"
#include "experiments/run/experiment_spec.hpp"
#include "experiments/run/study/optimiser_search.hpp"
#include "experiments/run/study/sobol.hpp"
#include "experiments/run/study/study_candidates.hpp"
#include "reports/report/results_table.hpp"
#include "tests/support/cli_runner.hpp"
#include "tests/support/scenarios.hpp"

namespace pedilab {
namespace {

namespace fs = std::filesystem;
using ::testing::HasSubstr;

TEST(Sobol, FirstPointsAreTheKnownOnesAndEveryDimensionIsStratified) {
  SobolSequence sobol(kMaxSobolDimensions);
  std::vector<std::vector<double>> points;
  for (int i = 0; i < 1024; ++i) points.push_back(sobol.next());
  const double first[] = {0.0, 0.5, 0.75, 0.25, 0.375, 0.875, 0.625, 0.125};
  const double second[] = {0.0, 0.5, 0.25, 0.75, 0.375, 0.875, 0.125, 0.625};
  for (int i = 0; i < 8; ++i) {
    EXPECT_EQ(points[static_cast<std::size_t>(i)][0], first[i]) << i;
    EXPECT_EQ(points[static_cast<std::size_t>(i)][1], second[i]) << i;
  }
  // A (t, s)-sequence in base 2: the first 2^m points put exactly one point in each of the 2^m
  // equal bins of every coordinate.
  for (int d = 0; d < kMaxSobolDimensions; ++d) {
    for (int m : {4, 7, 10}) {
      const int n = 1 << m;
      std::vector<int> bins(static_cast<std::size_t>(n), 0);
      for (int i = 0; i < n; ++i) ++bins[static_cast<std::size_t>(points[static_cast<std::size_t>(i)][static_cast<std::size_t>(d)] * n)];
      EXPECT_TRUE(std::all_of(bins.begin(), bins.end(), [](int b) { return b == 1; })) << "dimension " << d << ", 2^" << m;
    }
  }
  EXPECT_THROW(SobolSequence(kMaxSobolDimensions + 1), std::invalid_argument);
}

class StudyRuns : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() / ("pedilab-study-" + std::to_string(::getpid()) + "-" +
                                        ::testing::UnitTest::GetInstance()->current_test_info()->name());
    fs::remove_all(dir_);
    fs::create_directories(dir_);
  }
  void TearDown() override { fs::remove_all(dir_); }

  std::string scenario(const char* name) const { return (test::scenario_folder() / (std::string(name) + ".yaml")).string(); }
  // A fast study (LIPM stage only) of bcr's lateral weights and beta.
  std::string experiment(const std::string& method, int evaluations, int seed = 3) const {
    return "name: study\nplanners: [bcr]\nscenarios: [" + scenario("walk-forward") + ", " + scenario("side-step") +
           ", " + scenario("start-stop") + "]\nstages: [lipm]\nstudy:\n  planner: bcr\n"
           "  train: [walk-forward, side-step]\n  test: [start-stop]\n  variables:\n"
           "    weights.y: {bounds: [[1, 100], [0.01, 1], [0.1, 10], [1, 100]]}\n"
           "    beta: {bounds: [0.4, 1.2], scale: linear}\n"
           "  method: " + method + "\n  evaluations: " + std::to_string(evaluations) + "\n  seed: " +
           std::to_string(seed) + "\n  objective: {lipm.y.com_goal_gap_max: 10.0, lipm.y.velocity_goal_gap_max: 1.0}\n"
           "  pareto: [lipm.y.com_goal_gap_max, lipm.y.velocity_goal_gap_max]\n";
  }
  fs::path run(const std::string& name, const std::string& text) {
    const fs::path file = dir_ / (name + ".yaml");
    std::ofstream(file) << text;
    const fs::path out = dir_ / name;
    const auto r = test::run_pedilab({"run", file.string(), "--out", out.string()}, "");
    EXPECT_EQ(r.exit_code, 0) << r.err;
    return out;
  }
  fs::path dir_;
};

TEST_F(StudyRuns, TheSearchNeverEvaluatesATestScenario) {
  if (!optimisers_available()) GTEST_SKIP() << "the study's NLopt optimisers: built with PEDILAB_WITH_NLOPT=OFF";
  const fs::path out = run("split", experiment("sbplx", 30));
  const ResultsTable t = ResultsTable::from_csv(test::read_file(out / "results.csv"));
  std::map<std::string, int> search, test_rows;
  std::set<std::string> test_candidates;
  for (std::size_t r = 0; r < t.rows.size(); ++r) {
    const std::string& label = t.text(r, "variation");
    if (label.rfind("study:", 0) == 0) ++search[t.text(r, "scenario")];
    if (label.rfind("study-test:", 0) == 0) {
      ++test_rows[t.text(r, "scenario")];
      test_candidates.insert(label.substr(0, label.find(' ')));
    }
  }
  // 30 candidates and the reference on each training scenario, none on the test scenario.
  EXPECT_EQ(search["walk-forward"], 31);
  EXPECT_EQ(search["side-step"], 31);
  EXPECT_EQ(search.count("start-stop"), 0u);
  // Only the final candidates (best, paper, the Pareto members) on the test scenario.
  const ResultsTable summary = ResultsTable::from_csv(test::read_file(out / "study_summary.csv"));
  std::set<std::string> final_ids;
  for (std::size_t r = 0; r < summary.rows.size(); ++r) final_ids.insert("study-test:" + summary.text(r, "id"));
  EXPECT_EQ(test_candidates, final_ids);
  EXPECT_EQ(test_rows["start-stop"], static_cast<int>(final_ids.size()));
  EXPECT_EQ(summary.text(0, "candidate"), "best");
  EXPECT_EQ(summary.text(1, "candidate"), "paper");
  EXPECT_TRUE(summary.number(0, "test_objective").has_value());
}

TEST_F(StudyRuns, AResumedStudyReplaysTheSamePathAndGivesTheSameStudyCsv) {
  if (!optimisers_available()) GTEST_SKIP() << "the study's NLopt optimisers: built with PEDILAB_WITH_NLOPT=OFF";
  const std::string text = experiment("sbplx", 40);
  const fs::path whole = run("whole", text);
  // A run killed part-way leaves its journal holding the points it finished: keep a prefix of it.
  const fs::path cut = dir_ / "cut";
  fs::create_directories(cut);
  std::ifstream in(whole / "journal.csv");
  std::ofstream journal(cut / "journal.csv");
  std::string line;
  for (int n = 0; std::getline(in, line) && n < 40; ++n) journal << line << '\n';
  journal.close();
  const auto r = test::run_pedilab({"run", (dir_ / "whole.yaml").string(), "--out", cut.string()}, "");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_THAT(r.err, HasSubstr("resuming"));
  EXPECT_EQ(test::read_file(cut / "study.csv"), test::read_file(whole / "study.csv"));
  EXPECT_EQ(test::read_file(cut / "study_summary.csv"), test::read_file(whole / "study_summary.csv"));
}

TEST_F(StudyRuns, EveryMethodStaysInItsBoundsAndIsDeterministicForItsSeed) {
  if (!optimisers_available()) GTEST_SKIP() << "the study's NLopt optimisers: built with PEDILAB_WITH_NLOPT=OFF";
  for (const char* method : {"random", "lhs", "sobol", "bobyqa", "sbplx", "crs2", "isres", "direct-l", "esch", "mlsl"}) {
    SCOPED_TRACE(method);
    const fs::path a = run(std::string(method) + "-a", experiment(method, 24));
    const fs::path b = run(std::string(method) + "-b", experiment(method, 24));
    const std::string study = test::read_file(a / "study.csv");
    EXPECT_EQ(study, test::read_file(b / "study.csv"));
    const ResultsTable t = ResultsTable::from_csv(study);
    EXPECT_EQ(t.rows.size(), 25u);  // the reference and 24 candidates
    for (std::size_t r = 1; r < t.rows.size(); ++r) {
      const double q1 = *t.number(r, "weights.y.q1"), q2 = *t.number(r, "weights.y.q2");
      const double q3 = *t.number(r, "weights.y.q3"), q4 = *t.number(r, "weights.y.q4");
      const double beta = *t.number(r, "beta");
      EXPECT_TRUE(q1 >= 1 && q1 <= 100 && q2 >= 0.01 && q2 <= 1 && q3 >= 0.1 && q3 <= 10 && q4 >= 1 && q4 <= 100)
          << t.text(r, "candidate");
      EXPECT_TRUE(beta >= 0.4 && beta <= 1.2) << t.text(r, "candidate");
    }
  }
  // Another seed, another path (for the stochastic methods).
  EXPECT_NE(test::read_file(run("crs2-seed", experiment("crs2", 24, 4)) / "study.csv"),
            test::read_file(dir_ / "crs2-a" / "study.csv"));
}

// Cross-validation re-uses every candidate's rows: fold f's choice is the least mean objective
// over the other folds' scenarios in study.csv, and its held-out objective is its own row there.
TEST_F(StudyRuns, EachFoldsChoiceIsTheBestOnTheOtherFoldsAndIsScoredOnItsOwn) {
  std::string text = experiment("sobol", 12);
  text.replace(text.find("  train: [walk-forward, side-step]\n  test: [start-stop]\n"),
               std::string("  train: [walk-forward, side-step]\n  test: [start-stop]\n").size(),
               "  folds: 3\n  equivalence_margin: 0.01\n");
  const fs::path out = run("folds", text);
  const ResultsTable study = ResultsTable::from_csv(test::read_file(out / "study.csv"));
  const ResultsTable cv = ResultsTable::from_csv(test::read_file(out / "cross_validation.csv"));
  const std::vector<std::string> scenarios{"walk-forward", "side-step", "start-stop"};  // the experiment's order
  ASSERT_EQ(cv.rows.size(), 3u);
  for (std::size_t held = 0; held < 3; ++held) {
    SCOPED_TRACE(scenarios[held]);
    EXPECT_EQ(cv.text(held, "scenario"), scenarios[held]);
    EXPECT_EQ(*cv.number(held, "fold"), static_cast<double>(held + 1));
    std::string best;
    double least = 1e300;
    for (std::size_t r = 0; r < study.rows.size(); ++r) {
      double others = 0.0;
      for (std::size_t s = 0; s < 3; ++s) {
        if (s != held) others += *study.number(r, "objective." + scenarios[s]) / 2.0;
      }
      if (others < least) {
        least = others;
        best = study.text(r, "candidate");
      }
    }
    EXPECT_EQ(cv.text(held, "tuned"), best);
    for (std::size_t r = 0; r < study.rows.size(); ++r) {
      const std::string id = study.text(r, "candidate");
      if (id == best) {
        EXPECT_EQ(*cv.number(held, "tuned_objective"), *study.number(r, "objective." + scenarios[held]));
      }
      if (id == "paper") {
        EXPECT_EQ(*cv.number(held, "reference_objective"), *study.number(r, "objective." + scenarios[held]));
      }
    }
  }
  // No test phase: every row is the search's; the report says the held-out comparison.
  const ResultsTable results = ResultsTable::from_csv(test::read_file(out / "results.csv"));
  for (std::size_t r = 0; r < results.rows.size(); ++r) EXPECT_EQ(results.text(r, "variation").rfind("study-test:", 0), std::string::npos);
  const std::string report = test::read_file(out / "report.md");
  EXPECT_THAT(report, HasSubstr("Cross-validation over 3 folds"));
  EXPECT_THAT(report, HasSubstr("Equivalence within +/-0.01"));
}

TEST(StudySection, BadSectionsAreRefusedAtTheirLine) {
  const fs::path dir = fs::temp_directory_path() / ("pedilab-study-bad-" + std::to_string(::getpid()));
  fs::create_directories(dir);
  const std::string head = "name: s\nplanners: [bcr, nlp-qp]\nscenarios: [" +
                           (test::scenario_folder() / "walk-forward.yaml").string() + ", " +
                           (test::scenario_folder() / "side-step.yaml").string() + "]\nstages: [lipm]\nstudy:\n";
  const std::string tail = "  method: lhs\n  evaluations: 4\n  objective: {lipm.y.com_goal_gap_max: 1}\n"
                           "  pareto: [lipm.y.com_goal_gap_max, lipm.x.com_goal_gap_max]\n";
  const std::pair<std::string, std::string> cases[] = {
      {"  planner: bcr\n  train: [walk-forward]\n  variables:\n    weights.z: {bounds: [[1, 2]]}\n",
       ":9: study.variables.weights.z: unknown variable"},
      {"  planner: bcr\n  train: [walk-forward]\n  test: [side-step, walk-forward]\n  variables:\n    beta: {bounds: [0.4, 1]}\n",
       ":8: study.test[1]: 'walk-forward' is also a training scenario"},
      {"  planner: bcr\n  train: [walk-forward]\n  variables:\n    beta: {bounds: [1.2, 0.4]}\n",
       ":9: study.variables.beta.bounds: must be [lower, upper] with lower < upper, got [1.2, 0.4]"},
      {"  planner: bcr\n  train: [walk-forward]\n  variables:\n    weights.y: {bounds: [[1, 100], [0.01, 1], [0.1, 10]]}\n",
       ":9: study.variables.weights.y.bounds: must be four [lower, upper] pairs"},
      {"  planner: bcr\n  train: [walk-fwd]\n  variables:\n    beta: {bounds: [0.4, 1]}\n",
       ":7: study.train[0]: 'walk-fwd' is not one of the experiment's scenarios"},
      {"  planner: nlp-qp\n  train: [walk-forward]\n  variables:\n    smoothness: {bounds: [1.0e-5, 1.0e4]}\n",
       ":9: study.variables.smoothness.bounds: 10000 is outside [0, 50]"},
      {"  planner: nlp-qp\n  train: [walk-forward]\n  variables:\n    smoothness: {bounds: [0, 1], scale: log}\n",
       ":9: study.variables.smoothness.bounds: a log-scale variable needs bounds > 0"},
      {"  planner: bcr\n  train: [walk-forward]\n  variables:\n    beta: {bounds: [0.4, 1], scale: cubic}\n",
       ":9: study.variables.beta.scale: must be log or linear"},
      {"  planner: bcr\n  folds: 2\n  train: [walk-forward, side-step]\n  test: [side-step]\n  variables:\n"
       "    beta: {bounds: [0.4, 1]}\n",
       ":9: study.test: with folds every scenario is held out once: give train only"},
      {"  planner: bcr\n  folds: 1\n  variables:\n    beta: {bounds: [0.4, 1]}\n", ":7: study.folds: must be >= 2, got 1"},
      {"  planner: bcr\n  folds: 3\n  variables:\n    beta: {bounds: [0.4, 1]}\n",
       ":7: study.folds: 3 folds of 2 training scenarios: at most one fold per scenario"},
      {"  planner: bcr\n  train: [walk-forward]\n  equivalence_margin: 0.1\n  variables:\n    beta: {bounds: [0.4, 1]}\n",
       ":8: study.equivalence_margin: needs folds"},
      {"  planner: bcr\n  folds: 2\n  equivalence_margin: -1\n  variables:\n    beta: {bounds: [0.4, 1]}\n",
       ":8: study.equivalence_margin: must be > 0, got -1"},
  };
  for (const auto& [section, message] : cases) {
    const fs::path file = dir / "bad.yaml";
    std::ofstream(file) << head + section + tail;
    try {
      load_experiment(file, default_registries(), {"lipm"});
      ADD_FAILURE() << section;
    } catch (const ConfigError& e) {
      EXPECT_THAT(e.what(), HasSubstr(file.string() + message));
    }
  }
  if (optimisers_available()) {  // an optimiser's path depends on its training set: no folds
    const fs::path file = dir / "bad.yaml";
    std::string text = head + "  planner: bcr\n  folds: 2\n  variables:\n    beta: {bounds: [0.4, 1]}\n" + tail;
    text.replace(text.find("method: lhs"), 11, "method: sbplx");
    text.replace(text.find("evaluations: 4"), 14, "evaluations: 20");
    std::ofstream(file) << text;
    try {
      load_experiment(file, default_registries(), {"lipm"});
      ADD_FAILURE() << "sbplx with folds";
    } catch (const ConfigError& e) {
      EXPECT_THAT(e.what(), HasSubstr(file.string() + ":10: study.method: 'sbplx' cannot cross-validate"));
    }
  }
  fs::remove_all(dir);
}

}  // namespace
}  // namespace pedilab

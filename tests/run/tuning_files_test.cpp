// The per-family tuning studies (experiments/tuning/*.yaml) load against the registry and the
// stages as they stand (a renamed option or column fails here, not in a long run), and spend the
// same budget: the same scenarios and split, method, evaluation count, seed, objective, stages,
// stabilisers and driven trials, each tuning only its own planner's options. The comparison's fairness is checked by file.
#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <set>

#include "core/planning/planner_traits.hpp"
#include "experiments/registry/default_registries.hpp"
#include "experiments/run/default_stages.hpp"
#include "experiments/run/experiment_spec.hpp"

namespace pedilab {
namespace {

// As `pedilab run` loads it: a stage this build lacks (and what is built on it) skipped.
ExperimentSpec load_shipped(const std::filesystem::path& file) {
  return load_experiment(file, default_registries(), default_stages().names(), default_stages().unavailable());
}

// Whether this build drives (without MuJoCo the drive stages, and the ensembles with them, are skipped).
bool drives_here() {
  for (const auto& [name, why] : default_stages().unavailable()) {
    if (name == "drive-online") return false;
  }
  return true;
}

std::vector<std::filesystem::path> tuning_files() {
  std::vector<std::filesystem::path> out;
  for (const auto& e : std::filesystem::directory_iterator(std::filesystem::path(PEDILAB_SOURCE_DIR) / "experiments" / "tuning")) {
    if (e.path().extension() == ".yaml") out.push_back(e.path());
  }
  std::sort(out.begin(), out.end());
  return out;
}

TEST(TuningFiles, EveryFamilySpendsTheSameBudgetOnItsOwnOptions) {
  const auto files = tuning_files();
  ASSERT_GE(files.size(), 7u) << "one file per family: paper, adaptive, constrained QP, spline, preview, MPC, DCM";
  const ExperimentSpec first = load_shipped(files.front());
  ASSERT_TRUE(first.study) << files.front();
  std::set<std::string> families;
  for (const auto& file : files) {
    SCOPED_TRACE(file.filename().string());
    const ExperimentSpec spec = load_shipped(file);
    ASSERT_TRUE(spec.study);
    const StudySpec& s = *spec.study;
    const StudySpec& f = *first.study;
    EXPECT_FALSE(s.test.empty()) << "a held-out test set";
    EXPECT_EQ(s.train, f.train);
    EXPECT_EQ(s.test, f.test);
    EXPECT_EQ(s.method, f.method);
    EXPECT_EQ(s.evaluations, f.evaluations);
    EXPECT_EQ(s.seed, f.seed);
    EXPECT_EQ(s.objective, f.objective);
    EXPECT_EQ(spec.stages, first.stages);
    // The same driven trials: the objective is on what the robot does.
    if (drives_here()) {
      ASSERT_TRUE(spec.ensemble && first.ensemble);
      EXPECT_EQ(spec.ensemble->trials, first.ensemble->trials);
      EXPECT_EQ(spec.ensemble->seed, first.ensemble->seed);
      ASSERT_EQ(spec.stabilisers.size(), first.stabilisers.size());
      for (std::size_t i = 0; i < spec.stabilisers.size(); ++i) {
        EXPECT_EQ(spec.stabilisers[i].name, first.stabilisers[i].name);
      }
    }
    EXPECT_EQ(spec.scenario_files, first.scenario_files);
    EXPECT_FALSE(s.variables.empty());
    const PlannerVariant* tuned = spec.variant_named(s.planner);
    ASSERT_NE(tuned, nullptr);
    families.insert(default_registries().planners.at(tuned->planner).traits.family);
  }
  EXPECT_EQ(families.size(), files.size()) << "one file per family, no family tuned twice";
}

// Every shipped experiment file (the default comparison, the robustness trials, the held-out weight
// study, the sweeps, the tuning studies) loads: README commands never meet a stale key.
TEST(ShippedExperiments, EveryExperimentFileLoads) {
  const auto root = std::filesystem::path(PEDILAB_SOURCE_DIR) / "experiments";
  int loaded = 0;
  for (const auto& e : std::filesystem::recursive_directory_iterator(root)) {
    // Scenario files (experiments/scenarios and its per-robot folders) are not experiments.
    const auto relative = std::filesystem::relative(e.path(), root);
    if (e.path().extension() != ".yaml" || *relative.begin() == "scenarios") continue;
    SCOPED_TRACE(e.path().string());
    EXPECT_NO_THROW(load_shipped(e.path()));
    ++loaded;
  }
  EXPECT_GE(loaded, 11);
}

// The held-out study cross-validates over every scenario (each held out once) on driven trials.
TEST(ShippedExperiments, TheHeldOutStudyCrossValidatesOnDrivenTrials) {
  const auto file = std::filesystem::path(PEDILAB_SOURCE_DIR) / "experiments" / "weights-heldout.yaml";
  const ExperimentSpec spec = load_shipped(file);
  ASSERT_TRUE(spec.study);
  EXPECT_GE(spec.study->folds, 2);
  EXPECT_TRUE(spec.study->test.empty());
  EXPECT_EQ(spec.study->train.size(), spec.scenarios.size());
  EXPECT_GT(spec.study->equivalence_margin, 0.0);
  if (drives_here()) {
    ASSERT_TRUE(spec.ensemble);
    EXPECT_GE(spec.ensemble->trials, 2);
  }
}

}  // namespace
}  // namespace pedilab

// The twin studies behind the README's adaptive-versus-fixed comparison load against the registry
// and the stages as they stand (a renamed option or column fails here, not in a long run), and
// spend the same budget on the same split, objective and seed: the comparison is fair by file.
#include <gtest/gtest.h>

#include <filesystem>

#include "experiments/registry/default_registries.hpp"
#include "experiments/run/default_stages.hpp"
#include "experiments/run/experiment_spec.hpp"

namespace pedilab {
namespace {

ExperimentSpec load_study(const std::string& name) {
  const auto path = std::filesystem::path(PEDILAB_SOURCE_DIR) / "tests" / "adaptive" / "studies" / (name + ".yaml");
  return load_experiment(path, default_registries(), default_stages().names());
}

TEST(AdaptiveStudyFiles, LoadAndMatchInEverythingButWhatTheyTune) {
  const ExperimentSpec fixed = load_study("fixed-weights");
  const ExperimentSpec adaptive = load_study("adaptive-options");
  ASSERT_TRUE(fixed.study && adaptive.study);
  const StudySpec& f = *fixed.study;
  const StudySpec& a = *adaptive.study;
  EXPECT_EQ(f.planner, "bcr");
  EXPECT_EQ(a.planner, "bcr-adaptive");
  EXPECT_EQ(f.train, a.train);
  EXPECT_EQ(f.test, a.test);
  EXPECT_FALSE(f.test.empty());
  EXPECT_EQ(f.method, a.method);
  EXPECT_EQ(f.evaluations, a.evaluations);
  EXPECT_EQ(f.seed, a.seed);
  EXPECT_EQ(f.objective, a.objective);
  EXPECT_EQ(fixed.stages, adaptive.stages);
  EXPECT_EQ(fixed.scenario_files, adaptive.scenario_files);
  for (const StudyVariable& v : a.variables) EXPECT_EQ(v.target, VariableTarget::PlannerOption) << v.key;
  for (const StudyVariable& v : f.variables) EXPECT_EQ(v.target, VariableTarget::Weights) << v.key;
}

}  // namespace
}  // namespace pedilab

#pragma once
// The tuning study section of an experiment file: candidates for a planner's variables (the
// relaxation weights, interval settings, any numeric option of the planner), each evaluated on
// the training scenarios; the best and the Pareto-optimal candidates, and the reference, then on
// the held-out test scenarios, which the search never sees.
//
//   study:
//     planner: bcr                            # one of the experiment's planners (or a registered one)
//     train: [walk-forward, side-step]        # scenario names among the experiment's scenarios
//     test: [start-stop, walk-long]           # optional; evaluated only with the final candidates
//     variables:                              # each sampled within its bounds
//       weights.x: {bounds: [[1, 100], [0.01, 1], [0.1, 10], [1, 100]]}   # q1..q4, log-uniform
//       weights.y: {bounds: [[1, 100], [0.01, 1], [0.1, 10], [1, 100]]}
//       beta: {bounds: [0.4, 1.2], scale: linear}   # T, beta, lift, com_height (linear by default)
//       smoothness: {bounds: [1.0e-5, 1.0]}   # an option of the planner (log if the option says so)
//     method: sbplx        # grid | random | lhs | sobol | bobyqa | sbplx | crs2 | isres | direct-l | esch | mlsl
//     evaluations: 400     # candidates evaluated (grid: count values per dimension instead)
//     seed: 3
//     objective: {wb.zmp_violation_integral: 1.0, lipm.com_goal_gap_max: 10.0}   # weighted sum, minimised
//     pareto: [wb.zmp_violation_integral, lipm.com_goal_gap_max]                # two columns, minimised
//     failure_penalty: 1000  # optional: a scenario's objective when its point failed
//     folds: 5               # optional: k-fold cross-validation over `train` (no `test` then)
//     equivalence_margin: 0.05  # optional, with folds: the objective difference called "equivalent"
//
// With `folds: k` the training scenarios (every scenario of the experiment if `train` is left
// out) are split into k folds, scenario i into fold i mod k; for each fold the candidate with the
// least objective on the other folds is chosen and scored on that fold, which its choice never
// saw, beside the reference. Every scenario is so held out once, and the report tests the tuned
// choice against the reference over those held-out scenarios (paired). Only the samplers (grid,
// random, lhs, sobol) cross-validate: their candidates do not depend on the training set, so each
// candidate's rows serve every fold; an optimiser's path would need a search per fold.
//
// A candidate's objective is the mean over the training scenarios of each scenario's weighted
// sum; a scenario whose point failed (no plan, IK failure, a column left empty) counts as
// failure_penalty. Falls count through the objective (e.g. `drive.fell: 100`).
//
// The reference candidate ("paper") is always evaluated: the paper's (10, 0.1, 1, 20) for the
// weights, the planner's defaults for its options, the scenario's own values for interval settings.
//
// Earlier keys still work: `scenario: NAME` (train: [NAME]), `axis: x|y` with
// `bounds: {q1: [lo, hi], ..., q4: [...]}` (variables: {weights.AXIS: ...}), and `count`.

#include <array>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "experiments/scenario/scenario.hpp"

namespace pedilab {

enum class StudyMethod { Grid, Random, LatinHypercube, Sobol, Bobyqa, Sbplx, Crs2, Isres, DirectL, Esch, Mlsl };

const char* to_string(StudyMethod method);
// Samplers choose every candidate up front (evaluated in parallel); the others are NLopt's.
bool is_sampler(StudyMethod method);

enum class VariableTarget { Weights, IntervalSetting, PlannerOption };
enum class VariableScale { Log, Linear };

struct StudyVariable {
  std::string key;       // "weights.y", "beta", "smoothness"
  VariableTarget target = VariableTarget::PlannerOption;
  int axis = 0;          // weights: 0 = x, 1 = y
  std::optional<double> IntervalOverrides::*setting = nullptr;  // interval settings: which one
  bool integer = false;  // an integer option: values rounded
  VariableScale scale = VariableScale::Log;
  std::vector<std::pair<double, double>> bounds;  // per dimension: 4 for weights, else 1
  // The reference candidate's values (empty for interval settings: the scenario's own).
  std::vector<double> reference;

  std::size_t dimensions() const { return bounds.size(); }
  // "weights.y.q1" ..., or the key itself.
  std::string dimension_name(std::size_t i) const;
};

struct StudySpec {
  std::string planner;
  std::vector<std::string> train;
  std::vector<std::string> test;
  std::vector<StudyVariable> variables;
  StudyMethod method = StudyMethod::LatinHypercube;
  int count = 0;        // grid: values per dimension
  int evaluations = 0;  // every other method: candidates (the reference comes on top)
  unsigned seed = 1;
  std::vector<std::pair<std::string, double>> objective;  // column, weight
  std::array<std::string, 2> pareto;                      // columns minimised jointly
  double failure_penalty = 1e3;
  int folds = 0;                   // 0: no cross-validation
  double equivalence_margin = 0.0; // with folds; 0: no equivalence test

  // The fold of the i-th training scenario.
  int fold_of(std::size_t i) const { return static_cast<int>(i % static_cast<std::size_t>(folds)); }

  std::size_t dimensions() const;
  std::vector<std::string> dimension_names() const;
};

}  // namespace pedilab

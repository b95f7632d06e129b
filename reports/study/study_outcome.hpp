#pragma once
// A study's results: study.csv (every candidate the search evaluated, its variables, its objective
// per training scenario and their mean, the Pareto columns, whether it is on the front),
// study_summary.csv (the final candidates, best, paper and the Pareto members, on the training and
// the test scenarios, objective and each of its terms), and the report section: best against the
// paper on train and test, the generalisation gap, the Pareto front on the test set, and how the
// objective responds to each variable (reports/sections/study_section.cpp, which writes the CSVs into
// the report folder and the plots under figures/study). Made from the study's outcome as plain
// data; the experiment layer fills it in (experiments/run/study/describe_study.hpp).

#include <array>
#include <optional>
#include <string>
#include <utility>
#include <vector>


namespace pedilab {

// A candidate's score on a set of scenarios (NaN where a term failed).
struct StudyScores {
  double objective = 0.0;
  std::vector<double> terms;  // per objective column
  std::array<double, 2> pareto{};
  std::vector<std::string> trials;  // per term, one scenario's score only: a fall rate's trial outcomes (S/F)
};

struct StudyCandidateOutcome {
  std::string id;                      // "paper", or the search's id
  std::vector<double> values;          // per dimension (NaN: not set)
  std::string description;             // its variables, said
  std::vector<double> train_by_scenario;  // the objective on each training scenario
  StudyScores train;
  std::optional<StudyScores> test;     // the final candidates only, with test scenarios
};

// Cross-validation (study: {folds: k}): each fold's choice, made on the other folds.
struct StudyFoldOutcome {
  std::vector<std::string> held_out;  // its scenarios
  std::string best;                   // the chosen candidate (its variables: study.csv)
  double train_objective = 0.0;       // on the other folds
};

// A scenario held out once: its fold's choice and the reference on it.
struct StudyHeldOutOutcome {
  std::string scenario, tuned;
  int fold = 0;
  StudyScores tuned_score, reference_score;
};

struct StudyOutcome {
  std::string planner, method;
  std::vector<std::string> train, test;                   // scenarios
  std::vector<std::pair<std::string, double>> objective;  // column, weight
  std::vector<std::string> objective_labels;              // each column's "name [unit]"
  std::array<std::string, 2> pareto;                      // the two columns minimised jointly
  std::array<std::string, 2> pareto_labels;
  double failure_penalty = 0.0;
  std::vector<std::string> dimensions;                    // the variables' dimensions' names
  std::vector<bool> log_scale;                            // per dimension: sampled log-uniformly
  std::vector<StudyCandidateOutcome> candidates;          // in evaluation order, "paper" first
  std::string best;                                       // least training objective
  std::vector<std::string> front;                         // ids on the training Pareto front
  std::string search_status;
  int search_evaluations = 0;
  std::vector<StudyFoldOutcome> folds;         // empty without cross-validation
  std::vector<StudyHeldOutOutcome> held_out;   // in training-scenario order
  double equivalence_margin = 0.0;             // 0: no equivalence test
};

}  // namespace pedilab

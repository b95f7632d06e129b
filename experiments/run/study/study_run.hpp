#pragma once
// A study's run after the experiment's initial points: the optimiser's search (NLopt, one
// candidate at a time, each on every training scenario in parallel), then the final candidates
// (best, reference, Pareto front) on the held-out test scenarios. Every evaluation is a
// journaled point, so a resumed study replays the same path and reuses every row.

#include <map>
#include <string>
#include <utility>
#include <vector>

#include "experiments/run/journal.hpp"
#include "experiments/run/point_evaluator.hpp"
#include "experiments/run/study/study_candidates.hpp"
#include "experiments/run/study/study_objective.hpp"

namespace pedilab {

// One fold of a cross-validated study: the candidate chosen on the other folds.
struct StudyFold {
  std::vector<std::string> held_out;  // the fold's scenarios
  std::string best;                   // least objective on every other fold's scenarios
  StudyScore train;                   // its score there
};

// A scenario held out once: its fold's choice and the reference, scored on it.
struct HeldOutScore {
  std::string scenario;
  int fold = 0;
  std::string tuned;  // the fold's choice (candidate id)
  StudyScore tuned_score, reference_score;
};

struct StudyRun {
  std::vector<std::pair<std::string, Candidate>> candidates;  // in evaluation order, "paper" first
  std::string search_status;                                  // why the search stopped
  std::string best;                                           // id with the least training objective
  std::vector<std::string> front;                             // ids on the training Pareto front
  std::map<std::string, StudyScore> train, test;              // scores by candidate id
  int search_evaluations = 0;                                 // candidates evaluated (reference excluded)
  std::vector<StudyFold> folds;                               // with study.folds
  std::vector<HeldOutScore> held_out;                         // in training-scenario order
};

// The folds of a cross-validated sampler study from each candidate's score per training scenario
// (in study.train's order, every candidate of `order`): pure, so it is tested on its own.
void cross_validate(const StudySpec& study, const std::vector<std::pair<std::string, Candidate>>& order,
                    const std::map<std::string, std::vector<StudyScore>>& by_scenario, StudyRun& run);

// The reference and a sampler's candidates: those of initial_study_points().
std::vector<std::pair<std::string, Candidate>> initial_candidates(const StudySpec& study);

// Appends the points it evaluates to `points` (indices continuing).
StudyRun run_study(const ExperimentSpec& spec, const EvaluationContext& context, Journal& journal, int threads,
                   std::vector<ExperimentPoint>& points);

// At most this many Pareto members are carried to the test set (spread along the front).
inline constexpr std::size_t kMaxTestedFront = 12;

}  // namespace pedilab

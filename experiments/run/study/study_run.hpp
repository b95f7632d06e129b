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

struct StudyRun {
  std::vector<std::pair<std::string, Candidate>> candidates;  // in evaluation order, "paper" first
  std::string search_status;                                  // why the search stopped
  std::string best;                                           // id with the least training objective
  std::vector<std::string> front;                             // ids on the training Pareto front
  std::map<std::string, StudyScore> train, test;              // scores by candidate id
  int search_evaluations = 0;                                 // candidates evaluated (reference excluded)
};

// The reference and a sampler's candidates: those of initial_study_points().
std::vector<std::pair<std::string, Candidate>> initial_candidates(const StudySpec& study);

// Appends the points it evaluates to `points` (indices continuing).
StudyRun run_study(const ExperimentSpec& spec, const EvaluationContext& context, Journal& journal, int threads,
                   std::vector<ExperimentPoint>& points);

// At most this many Pareto members are carried to the test set (spread along the front).
inline constexpr std::size_t kMaxTestedFront = 12;

}  // namespace pedilab

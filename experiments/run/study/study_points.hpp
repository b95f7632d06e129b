#pragma once
// A study's experiment points: one per (candidate, scenario), labelled `study:ID ...` while the
// search evaluates it on a training scenario and `study-test:ID ...` when a final candidate is
// evaluated on a held-out one. Their keys are stable, so a resumed study finds its points.

#include <span>
#include <string>
#include <vector>

#include "experiments/run/experiment_spec.hpp"
#include "experiments/run/points.hpp"
#include "experiments/run/study/study_candidates.hpp"

namespace pedilab {

enum class StudyPhase { Search, Test };

// Points of one candidate (id "paper", "s17", "e23") on the named scenarios, indices from `first`.
std::vector<ExperimentPoint> candidate_points(const ExperimentSpec& spec, const Candidate& candidate,
                                              const std::string& id, std::span<const std::string> scenarios,
                                              StudyPhase phase, int first);

// The points known before the run: the reference candidate and a sampler's candidates, each on
// every training scenario.
std::vector<ExperimentPoint> initial_study_points(const ExperimentSpec& spec, int first);

// A results row's study phase and candidate id, from its `variation` label; false if not a study row.
bool parse_study_label(const std::string& label, StudyPhase& phase, std::string& id);

}  // namespace pedilab

#pragma once
// The points of an experiment: planners x scenarios x the cartesian product of the variations,
// in file order (the last variation varies fastest), then the sampled points of a weight study.
// A point's key names it stably for the resume journal.

#include <string>
#include <vector>

#include "experiments/run/experiment_spec.hpp"

namespace pedilab {

struct ExperimentPoint {
  int index = 0;
  std::string planner;
  int scenario = 0;              // into ExperimentSpec::scenarios
  IntervalOverrides variation;   // applied to the scenario's defaults
  std::string label;             // "T=0.6 beta=0.5", "study q=[...]", or "base"
  std::string key;               // planner|scenario|label
};

std::vector<ExperimentPoint> expand_points(const ExperimentSpec& spec);

// The study's sampled weight vectors (grid, random, Latin hypercube), log-spaced within bounds.
std::vector<RelaxationWeights> study_samples(const StudySpec& study);

// A point of the study with the given weights on the study's axis.
ExperimentPoint study_point(const ExperimentSpec& spec, const RelaxationWeights& q, int index,
                            const std::string& tag);

std::string weights_label(const RelaxationWeights& q);

}  // namespace pedilab

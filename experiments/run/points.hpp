#pragma once
// The points of an experiment: planners x scenarios x the cartesian product of the variations,
// in file order (the last variation varies fastest), then a study's points known before the run
// (experiments/run/study/study_points.hpp).
// A point's key names it stably for the resume journal.

#include <string>
#include <vector>

#include "experiments/run/experiment_spec.hpp"

namespace pedilab {

struct ExperimentPoint {
  int index = 0;
  std::string planner;           // the variant's name (results.csv's `planner`)
  std::string registered;        // the registered planner it configures
  OptionValues options;          // its option overrides: the variant's, then the variation's
  int scenario = 0;              // into ExperimentSpec::scenarios
  IntervalOverrides variation;   // applied to the scenario's defaults
  std::string label;             // "T=0.6 beta=0.5", "study:s12 weights.y=[...]", or "base"
  std::string key;               // planner|scenario|label

  // Names the configured planner (variant and options), so points that share it share it.
  std::string planner_instance() const;
};

std::vector<ExperimentPoint> expand_points(const ExperimentSpec& spec);

}  // namespace pedilab

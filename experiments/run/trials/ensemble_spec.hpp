#pragma once
// The `ensemble:` block of an experiment file: every drive stage (drive, drive-online) of every
// point becomes `trials` drives, trial i disturbed by the same draw for every planner, stabiliser
// and stepping layer (common random numbers, paired), and its columns the ensemble's statistics
// (experiments/run/stages/ensemble_columns.hpp):
//
//   ensemble:
//     trials: 8                    # >= 2
//     seed: 3
//     estimator: ..., push: ..., perturb: ...   # as robustness: (trials/trial_distribution.hpp)
//
// Without the block each drive stage drives once, undisturbed, as before.

#include "core/config/yaml_reader.hpp"
#include "experiments/run/trials/trial_distribution.hpp"

namespace pedilab {

struct EnsembleSpec : TrialDistribution {
  int trials = 0;
};

EnsembleSpec read_ensemble(const YamlReader& r, const YAML::Node& node);

}  // namespace pedilab

#pragma once
// The points of an experiment: planners x stabilisers x stepping layers x scenarios x the cartesian
// product of the variations, in file order (the last variation varies fastest), then a study's
// points known before the run (experiments/run/study/study_points.hpp), driven with the first
// stabiliser and stepping layer. The stabilisers and stepping layers multiply the points only when
// a stage drives the robot (ExperimentSpec::drives); otherwise a point has none.
// A point's key names it stably for the resume journal.

#include <optional>
#include <string>
#include <vector>

#include "experiments/run/experiment_spec.hpp"

namespace pedilab {

struct ExperimentPoint {
  int index = 0;
  std::string planner;           // the variant's name (results.csv's `planner`)
  std::string registered;        // the registered planner it configures
  OptionValues options;          // its option overrides: the variant's, then the variation's
  std::string stabiliser;        // the stabiliser variant's name (results.csv's `stabiliser`); empty: not driven
  std::string stepping;          // the stepping variant's name (results.csv's `stepping`); empty: not driven
  std::optional<double> replan_every = std::nullopt;  // the online drives' replan rate (results.csv's `replan_every`)
  int scenario = 0;              // into ExperimentSpec::scenarios
  IntervalOverrides variation;   // applied to the scenario's defaults
  std::string label;             // "T=0.6 beta=0.5", "study:s12 weights.y=[...]", or "base"
  // planner|scenario|label, or planner|stabiliser|scenario|label, with |stepping=NAME after the
  // stabiliser for a stepping layer other than none and |replan=DT for a replan rate (the keys of
  // runs before either, unchanged)
  std::string key;

  // Names the configured planner (variant and options), so points that share it share it.
  std::string planner_instance() const;
};

std::vector<ExperimentPoint> expand_points(const ExperimentSpec& spec);

// The journal key of a point (its planner, stabiliser, stepping and label set).
std::string point_key(const ExperimentPoint& point, const std::string& scenario);

// The stabiliser a study's points and the report's drive strips are driven with: the experiment's
// first when a stage drives the robot, else none ("").
std::string first_stabiliser(const ExperimentSpec& spec);
// ... and the stepping layer they are driven with.
std::string first_stepping(const ExperimentSpec& spec);

}  // namespace pedilab

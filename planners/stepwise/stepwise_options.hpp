#pragma once
// Options of the paper's stepwise planner (bcr and the cross-check solvers): fixed relaxation
// weights and beta for every interval, in place of the commands' (the scenario's), so that a
// tuned weight set is a planner variant like any other planner's tuned options. 0 keeps the
// command's value.

#include <array>

#include "core/lipm/axis_types.hpp"
#include "core/planning/options.hpp"

namespace pedilab {

struct StepwiseOptions {
  // q1..q4 per axis (x, y); a 0 keeps the command's value for that weight.
  std::array<std::array<double, 4>, 2> weights{};
  double beta = 0.0;  // 0: the command's

  // The weights and beta an interval is planned with.
  RelaxationWeights weights_for(int axis, const RelaxationWeights& command) const;
  double beta_for(double command) const { return beta > 0.0 ? beta : command; }
  bool overrides() const;
};

OptionsSchema<StepwiseOptions> stepwise_options_schema();

}  // namespace pedilab

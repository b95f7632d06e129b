#include "planners/stepwise/stepwise_options.hpp"

#include <fmt/format.h>

namespace pedilab {

RelaxationWeights StepwiseOptions::weights_for(int axis, const RelaxationWeights& command) const {
  const auto& q = weights[static_cast<std::size_t>(axis)];
  return {q[0] > 0.0 ? q[0] : command.q1, q[1] > 0.0 ? q[1] : command.q2, q[2] > 0.0 ? q[2] : command.q3,
          q[3] > 0.0 ? q[3] : command.q4};
}

bool StepwiseOptions::overrides() const {
  for (const auto& axis : weights) {
    for (double q : axis) {
      if (q > 0.0) return true;
    }
  }
  return beta > 0.0;
}

OptionsSchema<StepwiseOptions> stepwise_options_schema() {
  OptionsSchema<StepwiseOptions> s;
  for (int a = 0; a < 2; ++a) {
    for (int i = 0; i < 4; ++i) {
      s.real(fmt::format("weights.{}.q{}", a == 0 ? "x" : "y", i + 1),
             [a, i](StepwiseOptions& o) -> double& {
               return o.weights[static_cast<std::size_t>(a)][static_cast<std::size_t>(i)];
             },
             {.lower = 0.0, .upper = 1e6, .doc = "fixed relaxation weight for every interval; 0: the command's",
              .log_scale = true});
    }
  }
  s.real("beta", &StepwiseOptions::beta,
         {.lower = 0.0, .upper = 5.0, .doc = "fixed kick responsivity for every interval; 0: the command's"});
  return s;
}

}  // namespace pedilab

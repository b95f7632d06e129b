#pragma once
// The robustness section's design from an experiment's spec: what the trials compared and under
// which disturbances, said for the report layer's section (reports/robustness/robustness_results.hpp).

#include "experiments/run/robustness/robustness_spec.hpp"
#include "reports/robustness/robustness_results.hpp"

namespace pedilab {

RobustnessDesign robustness_design(const RobustnessSpec& spec);

}  // namespace pedilab

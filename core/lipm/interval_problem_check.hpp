#pragma once
// Validation of one interval problem, naming the offending field with the key users write
// (the `pedilab solve` JSON keys), so every entry point reports bad input the same way.

#include <optional>
#include <string>

#include "core/lipm/axis_types.hpp"

namespace pedilab {

struct FieldError {
  std::string key;
  std::string reason;
};

// Non-finite numbers, omega <= 0, T <= 0, beta <= 0 and any q_i <= 0 are refused.
std::optional<FieldError> check_interval_problem(const IntervalProblem& problem);

}  // namespace pedilab

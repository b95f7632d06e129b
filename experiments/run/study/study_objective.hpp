#pragma once
// The study's objective: a weighted sum of result columns of one point, to be minimised.

#include <optional>
#include <string>
#include <vector>

#include "experiments/run/study_spec.hpp"

namespace pedilab {

// Empty when a column the objective needs has no value (the point failed).
std::optional<double> study_objective(const StudySpec& study, const std::vector<std::string>& header,
                                      const std::vector<std::string>& cells);

// The columns the study refers to that `header` lacks (to refuse the file before running).
std::vector<std::string> missing_study_columns(const StudySpec& study, const std::vector<std::string>& header);

}  // namespace pedilab

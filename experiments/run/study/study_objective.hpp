#pragma once
// The study's objective: per scenario a weighted sum of result columns, per candidate the mean
// over scenarios; a scenario whose point failed (a column left empty) scores the failure penalty.

#include <array>
#include <span>
#include <string>
#include <vector>

#include "experiments/run/study/study_spec.hpp"

namespace pedilab {

struct StudyScore {
  double objective = 0.0;
  std::vector<double> terms;          // each objective column's value (NaN where it failed)
  std::array<double, 2> pareto{};     // the two Pareto columns (NaN where they failed)
  int failures = 0;                   // scenarios that scored the penalty
  // Per objective term: for an ensemble's fall rate (S.fall_rate) its trials' outcomes
  // (S.standing_by_trial, one S or F per trial), the pairs of a McNemar test; empty otherwise,
  // and in a mean over scenarios (the pairs are per scenario: cross_validate keeps those).
  std::vector<std::string> trials;
};

// The column holding a fall-rate term's trial outcomes ("drive_online.standing_by_trial" for
// "drive_online.fall_rate"); empty for any other column.
std::string trials_column_of(const std::string& column);

// One results row.
StudyScore score_row(const StudySpec& study, const std::vector<std::string>& header,
                     const std::vector<std::string>& cells);
// Several scenarios' scores: means (a failure makes a term's and the Pareto columns' mean NaN).
StudyScore mean_score(std::span<const StudyScore> scores);

// The columns the study refers to that `header` lacks (to refuse the file before running).
std::vector<std::string> missing_study_columns(const StudySpec& study, const std::vector<std::string>& header);

}  // namespace pedilab

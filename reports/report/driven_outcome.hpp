#pragma once
// How a drive stage ended at one row of results.csv, read alike whether the stage drove once
// (S.unfinished) or an ensemble of trials (S.trials, S.completed, S.standing_by_trial): what the
// report's falls, rings and fall rates are counted from, defined once.

#include <optional>
#include <span>
#include <string>
#include <vector>

#include "reports/report/results_table.hpp"

namespace pedilab {

// The stages that drive the robot, by their column prefix.
inline constexpr const char* kDrivenStages[] = {"drive", "drive_online"};

struct DrivenOutcome {
  int trials = 0;
  int not_standing = 0;  // fell, stopped (IK, unsolved plan) or diverged
  std::string standing_by_trial;  // one letter per trial (S standing, F not)
};

// Nullopt if `stage` did not run at `row` (no such column, or an empty cell).
std::optional<DrivenOutcome> driven_outcome(const ResultsTable& results, std::size_t row, const std::string& stage);

// Whether `stage`'s columns are an ensemble's.
bool is_ensemble(const ResultsTable& results, const std::string& stage);

// The drive stages that ran (a column of either kind), in kDrivenStages' order.
std::vector<std::string> driven_stages_of(const ResultsTable& results);

// Whether any drive stage ran.
bool any_drive_stage(const ResultsTable& results);

// Some trial of some drive stage at `row` did not end standing.
bool any_not_standing(const ResultsTable& results, std::size_t row);

}  // namespace pedilab

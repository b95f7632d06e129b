#pragma once
// A drive stage's columns over an ensemble of trials (`ensemble:`, trials/ensemble_spec.hpp): the
// statistics that stand for one drive's cells, declared from the stage's own rows so that a column
// added to the stage appears here too. For a stage with prefix S:
//   S.trials, S.completed (trials that ended standing), S.fall_rate (the share that did not: fell,
//   stopped (IK, unsolved plan) or diverged, as the robustness trials count it) with Wilson's 95 %
//   S.fall_rate_ci_low, S.fall_rate_ci_high; S.standing_by_trial, a letter per trial (S standing, F
//   not), for paired tests between points;
//   a word column (status, fall_cause): the counts of its values over the trials ("completed: 5;
//   fell: 3", most frequent first);
//   a number column M: S.M, its mean over the trials that ended standing, and the 95 % t interval
//   of that mean S.M_ci_low, S.M_ci_high (empty below two such trials; a NaN a trial measured
//   makes them NaN, never an empty cell); a timing column keeps its
//   unit suffix last (S.wall_us, S.wall_ci_low_us, S.wall_ci_high_us);
//   an outcome column (fell, fall_time, unfinished): none, the fall rate stands for it.

#include <span>
#include <string>
#include <vector>

#include "experiments/run/column_table.hpp"

namespace pedilab {

class EnsembleColumns {
 public:
  // `prefix` the stage's ("drive."), `specs` and `kinds` its rows' (ColumnTable::specs, kinds).
  EnsembleColumns(const std::string& prefix, const std::vector<ColumnSpec>& specs, const std::vector<CellKind>& kinds);

  const std::vector<ColumnSpec>& specs() const { return specs_; }

  // `trials`: one row of cells per trial, in the stage's rows' order; `standing[i]`: whether trial
  // i ended standing. Writes one cell per spec into `out`.
  void fill(const std::vector<std::vector<Cell>>& trials, const std::vector<bool>& standing, std::span<Cell> out) const;

 private:
  std::vector<ColumnSpec> specs_;
  std::vector<CellKind> kinds_;  // the stage's rows'
};

}  // namespace pedilab

#include "experiments/run/stages/ensemble_columns.hpp"

#include <algorithm>
#include <map>
#include <stdexcept>
#include <utility>

#include <fmt/format.h>

#include "reports/report/fall_statistics.hpp"
#include "reports/report/mean_interval.hpp"

namespace pedilab {

namespace {

// "value: n; ..." most frequent first (ties in the values' order); empty cells are left out.
std::string counts_of(const std::vector<std::vector<Cell>>& trials, std::size_t column) {
  std::map<std::string, int> counts;
  for (const auto& cells : trials) {
    if (const auto* word = std::get_if<std::string>(&cells[column])) ++counts[*word];
  }
  std::vector<std::pair<std::string, int>> sorted(counts.begin(), counts.end());
  std::stable_sort(sorted.begin(), sorted.end(), [](const auto& a, const auto& b) { return a.second > b.second; });
  std::string out;
  for (const auto& [word, n] : sorted) out += fmt::format("{}{}: {}", out.empty() ? "" : "; ", word, n);
  return out;
}

}  // namespace

EnsembleColumns::EnsembleColumns(const std::string& prefix, const std::vector<ColumnSpec>& specs,
                                 const std::vector<CellKind>& kinds)
    : kinds_(kinds) {
  if (specs.size() != kinds.size()) throw std::logic_error("EnsembleColumns: one kind per column");
  specs_ = {{prefix + "trials", "count", "trials driven (the experiment's ensemble)"},
            {prefix + "completed", "count", "of them, the trials that ended standing"},
            {prefix + "fall_rate", "1", "share of the trials that did not end standing (fell, stopped or diverged)"},
            {prefix + "fall_rate_ci_low", "1", "Wilson 95 % interval of that share, lower end"},
            {prefix + "fall_rate_ci_high", "1", "Wilson 95 % interval of that share, upper end"},
            {prefix + "standing_by_trial", "", "one letter per trial in trial order: S ended standing, F did not (the "
                                               "pairs of the report's tests: trial i is the same draw at every point)"}};
  for (std::size_t i = 0; i < specs.size(); ++i) {
    const ColumnSpec& s = specs[i];
    if (kinds[i] == CellKind::Word) {
      specs_.push_back({s.name, "", "counts over the trials of: " + s.meaning});
    } else if (kinds[i] == CellKind::Number) {
      specs_.push_back({s.name, s.unit, "mean over the trials that ended standing of: " + s.meaning});
      specs_.push_back({interval_column(s.name, "_ci_low"), s.unit, "95 % t interval of that mean, lower end"});
      specs_.push_back({interval_column(s.name, "_ci_high"), s.unit, "95 % t interval of that mean, upper end"});
    }
  }
}

void EnsembleColumns::fill(const std::vector<std::vector<Cell>>& trials, const std::vector<bool>& standing,
                           std::span<Cell> out) const {
  const int n = static_cast<int>(trials.size());
  const int completed = static_cast<int>(std::count(standing.begin(), standing.end(), true));
  const auto [low, high] = wilson_interval(n - completed, n);
  std::size_t k = 0;
  out[k++] = static_cast<double>(n);
  out[k++] = static_cast<double>(completed);
  out[k++] = n > 0 ? Cell(static_cast<double>(n - completed) / n) : Cell();
  out[k++] = n > 0 ? Cell(low) : Cell();
  out[k++] = n > 0 ? Cell(high) : Cell();
  std::string letters;
  for (bool s : standing) letters += s ? 'S' : 'F';
  out[k++] = letters;
  std::vector<double> values;
  for (std::size_t column = 0; column < kinds_.size(); ++column) {
    if (kinds_[column] == CellKind::Word) {
      out[k++] = counts_of(trials, column);
    } else if (kinds_[column] == CellKind::Number) {
      values.clear();
      for (std::size_t t = 0; t < trials.size(); ++t) {
        const auto* v = std::get_if<double>(&trials[t][column]);
        if (standing[t] && v) values.push_back(*v);
      }
      // Empty where there is nothing to average or no spread; a NaN a trial measured stays NaN
      // (results.csv's "nan"), never hidden as an empty cell.
      const MeanInterval m = mean_interval(values);
      out[k++] = values.empty() ? Cell() : Cell(m.mean);
      out[k++] = values.size() < 2 ? Cell() : Cell(m.low);
      out[k++] = values.size() < 2 ? Cell() : Cell(m.high);
    }
  }
}

}  // namespace pedilab

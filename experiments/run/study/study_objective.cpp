#include "experiments/run/study/study_objective.hpp"

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <limits>
#include <optional>

namespace pedilab {

namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

std::optional<double> cell_number(const std::vector<std::string>& header, const std::vector<std::string>& cells,
                                  const std::string& column) {
  const auto it = std::find(header.begin(), header.end(), column);
  if (it == header.end()) return std::nullopt;
  const std::string& cell = cells[static_cast<std::size_t>(it - header.begin())];
  if (cell.empty()) return std::nullopt;
  char* end = nullptr;
  const double v = std::strtod(cell.c_str(), &end);
  if (end != cell.c_str() + cell.size() || !std::isfinite(v)) return std::nullopt;
  return v;
}

}  // namespace

std::string trials_column_of(const std::string& column) {
  const std::string suffix = ".fall_rate";
  if (column.size() <= suffix.size() || column.compare(column.size() - suffix.size(), suffix.size(), suffix) != 0) {
    return {};
  }
  return column.substr(0, column.size() - suffix.size()) + ".standing_by_trial";
}

StudyScore score_row(const StudySpec& study, const std::vector<std::string>& header,
                     const std::vector<std::string>& cells) {
  StudyScore s;
  bool failed = false;
  for (const auto& [column, weight] : study.objective) {
    const auto v = cell_number(header, cells, column);
    s.terms.push_back(v.value_or(kNaN));
    const std::string trials = trials_column_of(column);
    const auto at = std::find(header.begin(), header.end(), trials);
    s.trials.push_back(trials.empty() || at == header.end() ? std::string()
                                                             : cells[static_cast<std::size_t>(at - header.begin())]);
    if (v) {
      s.objective += weight * *v;
    } else {
      failed = true;
    }
  }
  for (std::size_t i = 0; i < 2; ++i) s.pareto[i] = cell_number(header, cells, study.pareto[i]).value_or(kNaN);
  if (failed) {
    s.objective = study.failure_penalty;
    s.failures = 1;
  }
  return s;
}

StudyScore mean_score(std::span<const StudyScore> scores) {
  StudyScore m;
  if (scores.empty()) return m;
  const double n = static_cast<double>(scores.size());
  m.terms.assign(scores.front().terms.size(), 0.0);
  for (const StudyScore& s : scores) {
    m.objective += s.objective / n;
    m.failures += s.failures;
    for (std::size_t i = 0; i < m.terms.size(); ++i) m.terms[i] += s.terms[i] / n;  // NaN propagates
    for (std::size_t i = 0; i < 2; ++i) m.pareto[i] += s.pareto[i] / n;
  }
  return m;
}

std::vector<std::string> missing_study_columns(const StudySpec& study, const std::vector<std::string>& header) {
  std::vector<std::string> missing;
  auto check = [&](const std::string& c) {
    if (std::find(header.begin(), header.end(), c) == header.end()) missing.push_back(c);
  };
  for (const auto& term : study.objective) check(term.first);
  check(study.pareto[0]);
  check(study.pareto[1]);
  return missing;
}

}  // namespace pedilab

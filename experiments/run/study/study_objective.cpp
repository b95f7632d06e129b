#include "experiments/run/study/study_objective.hpp"

#include <algorithm>
#include <cstdlib>

namespace pedilab {

namespace {

std::optional<double> cell_number(const std::vector<std::string>& header, const std::vector<std::string>& cells,
                                  const std::string& column) {
  const auto it = std::find(header.begin(), header.end(), column);
  if (it == header.end()) return std::nullopt;
  const std::string& cell = cells[static_cast<std::size_t>(it - header.begin())];
  if (cell.empty()) return std::nullopt;
  char* end = nullptr;
  const double v = std::strtod(cell.c_str(), &end);
  if (end != cell.c_str() + cell.size()) return std::nullopt;
  return v;
}

}  // namespace

std::optional<double> study_objective(const StudySpec& study, const std::vector<std::string>& header,
                                      const std::vector<std::string>& cells) {
  double sum = 0.0;
  for (const auto& [column, weight] : study.objective) {
    const auto v = cell_number(header, cells, column);
    if (!v) return std::nullopt;
    sum += weight * *v;
  }
  return sum;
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

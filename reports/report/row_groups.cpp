#include "reports/report/row_groups.hpp"

#include <algorithm>

namespace pedilab {

std::vector<std::string> stabilisers_of(const ResultsTable& results) {
  std::vector<std::string> out;
  for (std::size_t r = 0; r < results.rows.size(); ++r) {
    const std::string& s = results.text(r, "stabiliser");
    if (!s.empty() && std::find(out.begin(), out.end(), s) == out.end()) out.push_back(s);
  }
  return out;
}

std::vector<std::string> stepping_of(const ResultsTable& results) {
  std::vector<std::string> out;
  for (std::size_t r = 0; r < results.rows.size(); ++r) {
    const std::string& s = results.text(r, "stepping");
    if (!s.empty() && std::find(out.begin(), out.end(), s) == out.end()) out.push_back(s);
  }
  return out;
}

std::vector<std::string> replan_rates_of(const ResultsTable& results) {
  std::vector<std::string> out;
  if (!results.column("replan_every")) return out;
  for (std::size_t r = 0; r < results.rows.size(); ++r) {
    const std::string& s = results.text(r, "replan_every");
    if (!s.empty() && std::find(out.begin(), out.end(), s) == out.end()) out.push_back(s);
  }
  return out;
}

std::string RowGrouping::label(const ResultsTable& results, std::size_t row) const {
  std::string label = results.text(row, "planner");
  const std::string& stabiliser = results.text(row, "stabiliser");
  if (by_stabiliser && !stabiliser.empty()) label += " / " + stabiliser;
  if (by_stepping) {
    const std::string& stepping = results.text(row, "stepping");
    if (!stepping.empty()) label += " / " + stepping;
  }
  if (by_replan) {
    const std::string& rate = results.text(row, "replan_every");
    if (!rate.empty()) label += " / replan " + rate;
  }
  return label;
}

}  // namespace pedilab

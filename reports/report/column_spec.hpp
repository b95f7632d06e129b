#pragma once
// What a column of results.csv is: its name, its unit ("" for words and plain ratios) and what it
// means. Declared once by whoever writes the column (a stage's rows, the point's factors) and read
// by columns.json and the report's labels (ResultsTable::label).

#include <string>
#include <string_view>

namespace pedilab {

struct ColumnSpec {
  std::string name;
  std::string unit;
  std::string meaning;
};

// The name of COLUMN's interval end `end` ("_ci_low", "_ci_high"), as an ensemble's columns are
// named: before a timing column's unit suffix, which stays last (drive.wall_ci_low_us).
inline std::string interval_column(const std::string& column, std::string_view end) {
  constexpr std::string_view unit = "_us";
  if (column.ends_with(unit)) return column.substr(0, column.size() - unit.size()) + std::string(end) + std::string(unit);
  return column + std::string(end);
}

}  // namespace pedilab

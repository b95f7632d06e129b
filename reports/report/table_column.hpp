#pragma once
// A column of the report's tables: which results.csv column, how a planner's many points are
// summarised in one cell, its unit, and which way is better (for marking the best value).

#include <optional>
#include <string>
#include <vector>

#include "reports/report/results_table.hpp"

namespace pedilab {

// How a planner's many points are summarised in one cell.
enum class Aggregate { Max, Min, Median, Sum, Mean };

// Which value of a column is the best one; None: no value is better than another.
enum class Better { None, Lower, Higher, NearerZero };

struct TableColumn {
  std::string column;  // a results.csv column
  std::string title;
  Aggregate aggregate = Aggregate::Max;
  double scale = 1.0;  // e.g. 1e3 for m -> mm
  std::string unit;
  Better better = Better::None;
};

const char* aggregate_name(Aggregate a);  // "max", "min", "median", "total", "mean"

// "title [unit, aggregate]" (or "title [aggregate]" without a unit).
std::string column_heading(const TableColumn& c);

// The column's values on `rows` (scaled), summarised; nullopt if no row holds a number.
std::optional<double> summarise_rows(const ResultsTable& t, const std::vector<std::size_t>& rows,
                                     const TableColumn& c);

}  // namespace pedilab

#pragma once
// The report's headline table: one row per planner variant, or per planner variant x stabiliser
// when more than one stabiliser drove the rows (reports/report/row_groups.hpp), its points
// aggregated over the scenarios and variations; a few columns, the best value of each in bold. The
// cross-check solvers (family "cross-check") are left out: they solve bcr's problem and have their
// own agreement table.

#include <string>
#include <vector>

#include "reports/report/results_table.hpp"
#include "reports/report/table_column.hpp"

namespace pedilab {

// The table holds at most this many columns, the planner's included.
inline constexpr std::size_t kHeadlineColumnsMax = 10;

struct HeadlineTable {
  std::vector<std::string> header;
  std::vector<std::vector<std::string>> rows;  // best cells as **value**
};

// Rows in order of the variants' first appearance; columns absent from `results` are skipped and
// only the first kHeadlineColumnsMax - 1 present ones kept. Values to 3 significant digits (0
// below 1e-9). In each column with a `better` direction, the cells showing the best value are
// bold, unless every row shows the same value.
HeadlineTable make_headline_table(const ResultsTable& results, const std::vector<TableColumn>& columns);

// The rows of `results` that are not cross-checks, grouped by planner variant (x stabiliser).
std::vector<std::pair<std::string, std::vector<std::size_t>>> headline_variants(const ResultsTable& results);

}  // namespace pedilab

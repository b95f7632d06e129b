#pragma once
// The columns of results.csv that the report's tables show (the headline table and the full
// comparison tables), and how each is summarised.

#include <vector>

#include "reports/report/report_writer.hpp"

namespace pedilab {

const std::vector<TableColumn>& comparison_columns();

// The headline table's columns (at most nine besides the planner), each with its better direction.
const std::vector<TableColumn>& headline_columns();

}  // namespace pedilab

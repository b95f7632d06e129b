#pragma once
// The columns of results.csv that the report's comparison tables show, and how each is summarised.

#include <vector>

#include "reports/report/report_writer.hpp"

namespace pedilab {

const std::vector<TableColumn>& comparison_columns();

}  // namespace pedilab

#pragma once
// What a column of results.csv is: its name, its unit ("" for words and plain ratios) and what it
// means. Declared once by whoever writes the column (a stage's rows, the point's factors) and read
// by columns.json and the report's labels (ResultsTable::label).

#include <string>

namespace pedilab {

struct ColumnSpec {
  std::string name;
  std::string unit;
  std::string meaning;
};

}  // namespace pedilab

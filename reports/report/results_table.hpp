#pragma once
// results.csv in memory: a header and rows of formatted cells, with numeric lookup by column.

#include <filesystem>
#include <optional>
#include <string>
#include <vector>

namespace pedilab {

struct ResultsTable {
  std::vector<std::string> header;
  std::vector<std::vector<std::string>> rows;
  // Each header column's unit as its writer declared it (ColumnSpec); empty when read from CSV.
  std::vector<std::string> units;

  std::optional<std::size_t> column(const std::string& name) const;
  // The cell as a number, if the column exists and the cell holds one.
  std::optional<double> number(std::size_t row, const std::string& name) const;
  const std::string& text(std::size_t row, const std::string& name) const;
  // "name [unit]" with the declared unit; the name alone without one.
  std::string label(const std::string& name) const;

  // RFC 4180 (core/csv/csv.hpp): cells holding commas, quotes or line breaks are quoted.
  std::string to_csv() const;
  static ResultsTable from_csv(const std::string& text);
};

}  // namespace pedilab

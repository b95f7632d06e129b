#include "reports/report/results_table.hpp"

#include <cstdlib>
#include <iterator>

#include "core/csv/csv.hpp"

namespace pedilab {

std::optional<std::size_t> ResultsTable::column(const std::string& name) const {
  for (std::size_t i = 0; i < header.size(); ++i) {
    if (header[i] == name) return i;
  }
  return std::nullopt;
}

std::string ResultsTable::label(const std::string& name) const {
  const std::optional<std::size_t> i = column(name);
  const std::string unit = i && *i < units.size() ? units[*i] : std::string();
  return unit.empty() ? name : name + " [" + unit + "]";
}

std::optional<double> ResultsTable::number(std::size_t row, const std::string& name) const {
  const auto c = column(name);
  if (!c || *c >= rows[row].size() || rows[row][*c].empty()) return std::nullopt;
  const std::string& cell = rows[row][*c];
  char* end = nullptr;
  const double v = std::strtod(cell.c_str(), &end);
  if (end != cell.c_str() + cell.size()) return std::nullopt;
  return v;
}

const std::string& ResultsTable::text(std::size_t row, const std::string& name) const {
  static const std::string empty;
  const auto c = column(name);
  return c && *c < rows[row].size() ? rows[row][*c] : empty;
}

std::string ResultsTable::to_csv() const {
  std::string out = csv_record(header);
  for (const auto& r : rows) out += csv_record(r);
  return out;
}

ResultsTable ResultsTable::from_csv(const std::string& text) {
  CsvRecords parsed = parse_csv(text);
  ResultsTable t;
  if (parsed.records.empty()) return t;
  t.header = std::move(parsed.records.front());
  t.rows.assign(std::make_move_iterator(parsed.records.begin() + 1), std::make_move_iterator(parsed.records.end()));
  return t;
}

}  // namespace pedilab

#include "reports/report/results_table.hpp"

#include <cstdlib>
#include <sstream>

namespace pedilab {

namespace {

std::vector<std::string> split(const std::string& line) {
  std::vector<std::string> fields;
  std::size_t start = 0;
  while (true) {
    const std::size_t comma = line.find(',', start);
    fields.push_back(line.substr(start, comma == std::string::npos ? std::string::npos : comma - start));
    if (comma == std::string::npos) break;
    start = comma + 1;
  }
  return fields;
}

}  // namespace

std::optional<std::size_t> ResultsTable::column(const std::string& name) const {
  for (std::size_t i = 0; i < header.size(); ++i) {
    if (header[i] == name) return i;
  }
  return std::nullopt;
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
  std::string out;
  auto line = [&](const std::vector<std::string>& cells) {
    for (std::size_t i = 0; i < cells.size(); ++i) out += (i ? "," : "") + cells[i];
    out += '\n';
  };
  line(header);
  for (const auto& r : rows) line(r);
  return out;
}

ResultsTable ResultsTable::from_csv(const std::string& text) {
  ResultsTable t;
  std::stringstream in(text);
  std::string line;
  if (std::getline(in, line)) t.header = split(line);
  while (std::getline(in, line)) {
    if (!line.empty()) t.rows.push_back(split(line));
  }
  return t;
}

}  // namespace pedilab

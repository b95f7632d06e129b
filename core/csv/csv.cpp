#include "core/csv/csv.hpp"

namespace pedilab {

std::string csv_cell(std::string_view cell) {
  if (cell.find_first_of(",\"\r\n") == std::string_view::npos) return std::string(cell);
  std::string out;
  out.reserve(cell.size() + 2);
  out += '"';
  for (char c : cell) {
    if (c == '"') out += '"';
    out += c;
  }
  out += '"';
  return out;
}

std::string csv_record(const std::vector<std::string>& cells) {
  std::string out;
  for (std::size_t i = 0; i < cells.size(); ++i) {
    if (i) out += ',';
    out += csv_cell(cells[i]);
  }
  out += '\n';
  return out;
}

CsvRecords parse_csv(std::string_view text) {
  CsvRecords out;
  std::vector<std::string> record;
  std::string cell;
  bool in_record = false;  // a character of the current record has been seen
  bool quoted = false;     // inside a quoted cell
  bool cell_was_quoted = false;
  const auto end_cell = [&] {
    record.push_back(std::move(cell));
    cell.clear();
    cell_was_quoted = false;
  };
  for (std::size_t i = 0; i < text.size(); ++i) {
    const char c = text[i];
    if (quoted) {
      if (c == '"') {
        if (i + 1 < text.size() && text[i + 1] == '"') {
          cell += '"';
          ++i;
        } else {
          quoted = false;
        }
      } else {
        cell += c;
      }
      continue;
    }
    if (c == '\n' || c == '\r') {
      if (c == '\r' && i + 1 < text.size() && text[i + 1] == '\n') ++i;
      if (in_record) {
        end_cell();
        out.records.push_back(std::move(record));
        record.clear();
        in_record = false;
      }
      out.terminated = out.records.size();
      out.terminated_size = i + 1;
      continue;
    }
    in_record = true;
    if (c == ',') {
      end_cell();
    } else if (c == '"' && cell.empty() && !cell_was_quoted) {
      quoted = true;
      cell_was_quoted = true;
    } else {
      cell += c;
    }
  }
  if (in_record) {  // a last record without a line break (or cut inside a quoted cell)
    end_cell();
    out.records.push_back(std::move(record));
  }
  return out;
}

}  // namespace pedilab

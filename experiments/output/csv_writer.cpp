#include "experiments/output/csv_writer.hpp"

#include <cmath>
#include <stdexcept>

#include <fmt/format.h>

#include "core/csv/csv.hpp"

namespace pedilab {

CsvWriter::CsvWriter(const std::filesystem::path& path, const std::vector<std::string>& header)
    : path_(path), out_(path), columns_(header.size()) {
  if (!out_) throw std::runtime_error(fmt::format("{}: cannot be written", path.string()));
  for (const auto& h : header) *this << h;
  end_row();
}

void CsvWriter::separate() {
  if (in_row_++ > 0) row_ += ',';
}

CsvWriter& CsvWriter::operator<<(double value) {
  if (!std::isfinite(value)) {
    throw std::runtime_error(fmt::format("{}: refusing to write a non-finite value in column {}",
                                         path_.string(), in_row_ + 1));
  }
  separate();
  row_ += fmt::format("{}", value);
  return *this;
}

CsvWriter& CsvWriter::operator<<(int value) {
  separate();
  row_ += fmt::format("{}", value);
  return *this;
}

CsvWriter& CsvWriter::operator<<(const std::string& word) {
  separate();
  row_ += csv_cell(word);
  return *this;
}

CsvWriter& CsvWriter::operator<<(const TableCell& cell) {
  std::visit([this](const auto& value) { *this << value; }, cell);
  return *this;
}

void CsvWriter::end_row() {
  if (in_row_ != columns_) {
    throw std::logic_error(fmt::format("{}: row with {} fields, header has {}", path_.string(),
                                       in_row_, columns_));
  }
  row_ += '\n';
  out_ << row_;
  row_.clear();
  in_row_ = 0;
}

void CsvWriter::close() {
  out_.close();
  if (!out_) throw std::runtime_error(fmt::format("{}: write failed", path_.string()));
}

void write_table_csv(const std::filesystem::path& path, const Table& table) {
  CsvWriter csv(path, table.header);
  for (const auto& row : table.rows) {
    for (const TableCell& cell : row) csv << cell;
    csv.end_row();
  }
  csv.close();
}

}  // namespace pedilab

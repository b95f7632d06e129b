#pragma once
// A minimal CSV writer: a header, then rows of numbers and words. Doubles are written in their
// shortest exact (round-trip) form, so equal inputs give byte-identical files. Words (and header
// names) are quoted per RFC 4180 where they must be (core/csv/csv.hpp, which also reads them back).

#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include "experiments/output/table.hpp"

namespace pedilab {

class CsvWriter {
 public:
  CsvWriter(const std::filesystem::path& path, const std::vector<std::string>& header);
  CsvWriter& operator<<(double value);
  CsvWriter& operator<<(int value);
  CsvWriter& operator<<(const std::string& word);
  CsvWriter& operator<<(const char* word) { return *this << std::string(word); }
  CsvWriter& operator<<(const TableCell& cell);
  void end_row();
  void close();  // flushes; throws if anything failed

 private:
  void separate();
  std::filesystem::path path_;
  std::ofstream out_;
  std::size_t columns_ = 0;
  std::size_t in_row_ = 0;
  std::string row_;
};

// The table's header and rows (non-finite numbers refused, as everywhere).
void write_table_csv(const std::filesystem::path& path, const Table& table);

}  // namespace pedilab

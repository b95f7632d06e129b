#pragma once
// CSV as RFC 4180 has it, the one writer and reader of every CSV file pedilab writes or reads back
// (results.csv, the journals, the run folders' tables):
//   - a cell holding a comma, a double quote, CR or LF is written in double quotes, its quotes
//     doubled; every other cell is written as it is;
//   - records end with LF (a CRLF is read as one line break too);
//   - reading is lenient where RFC 4180 is silent: a quote inside an unquoted cell and text after
//     a closing quote are kept as they are, and an empty line is no record at all.

#include <cstddef>
#include <string>
#include <string_view>
#include <vector>

namespace pedilab {

// One cell, quoted if it must be.
std::string csv_cell(std::string_view cell);
// One record: the cells, separated by commas, and a line break.
std::string csv_record(const std::vector<std::string>& cells);

struct CsvRecords {
  std::vector<std::vector<std::string>> records;
  // How many of `records` (from the front) ended with a line break, and the length of text they
  // span: the rest is a record cut short (no line break, or an unterminated quote), which a
  // reader of an append-only file (the journal) drops.
  std::size_t terminated = 0;
  std::size_t terminated_size = 0;
};

// Every record of `text`, including a last one without a line break.
CsvRecords parse_csv(std::string_view text);

}  // namespace pedilab

// RFC 4180 CSV: the one writer (csv_cell / csv_record, CsvWriter, ResultsTable::to_csv) and the
// one reader (parse_csv, ResultsTable::from_csv, the journal) agree on awkward cells: commas,
// quotes, CR, LF, empty cells, leading and trailing blanks.
#include <gtest/gtest.h>

#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include "core/csv/csv.hpp"
#include "experiments/output/csv_writer.hpp"
#include "experiments/run/journal.hpp"
#include "reports/report/results_table.hpp"
#include "tests/support/cli_runner.hpp"

namespace pedilab {
namespace {

namespace fs = std::filesystem;

const std::vector<std::string> kAwkward = {
    "plain", "a,b", "say \"hi\"", "\"", ",", "", "line\nbreak", "cr\rhere", "crlf\r\nhere", " spaced ", "trailing,",
    "\"quoted\"", "a\"b,c\nd", "x=1;y=2"};

class Csv : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() / ("pedilab-csv-" + std::to_string(::getpid()) + "-" +
                                        ::testing::UnitTest::GetInstance()->current_test_info()->name());
    fs::remove_all(dir_);
    fs::create_directories(dir_);
  }
  void TearDown() override { fs::remove_all(dir_); }
  fs::path dir_;
};

TEST_F(Csv, QuotesOnlyWhereNeededAndDoublesQuotes) {
  EXPECT_EQ(csv_cell("plain"), "plain");
  EXPECT_EQ(csv_cell(" spaced "), " spaced ");
  EXPECT_EQ(csv_cell(""), "");
  EXPECT_EQ(csv_cell("a,b"), "\"a,b\"");
  EXPECT_EQ(csv_cell("say \"hi\""), "\"say \"\"hi\"\"\"");
  EXPECT_EQ(csv_cell("line\nbreak"), "\"line\nbreak\"");
  EXPECT_EQ(csv_cell("cr\rhere"), "\"cr\rhere\"");
  EXPECT_EQ(csv_record({"a", "b,c", ""}), "a,\"b,c\",\n");
}

TEST_F(Csv, RoundTripsAwkwardCells) {
  std::string text = csv_record(kAwkward) + csv_record({"", ""}) + csv_record(kAwkward);
  const CsvRecords parsed = parse_csv(text);
  ASSERT_EQ(parsed.records.size(), 3u);
  EXPECT_EQ(parsed.records[0], kAwkward);
  EXPECT_EQ(parsed.records[1], (std::vector<std::string>{"", ""}));
  EXPECT_EQ(parsed.records[2], kAwkward);
  EXPECT_EQ(parsed.terminated, 3u);
  EXPECT_EQ(parsed.terminated_size, text.size());
}

TEST_F(Csv, ReadsCrlfAndALastLineWithoutBreakAndSkipsEmptyLines) {
  const CsvRecords parsed = parse_csv("a,b\r\n\r\n\"c\r\nd\",e\r\nf,\"g");
  ASSERT_EQ(parsed.records.size(), 3u);
  EXPECT_EQ(parsed.records[0], (std::vector<std::string>{"a", "b"}));
  EXPECT_EQ(parsed.records[1], (std::vector<std::string>{"c\r\nd", "e"}));
  EXPECT_EQ(parsed.records[2], (std::vector<std::string>{"f", "g"}));  // cut inside a quote
  EXPECT_EQ(parsed.terminated, 2u);
}

TEST_F(Csv, CsvWriterAndResultsTableRoundTrip) {
  std::vector<std::string> header = kAwkward;
  {
    CsvWriter csv(dir_ / "t.csv", header);
    for (const auto& cell : kAwkward) csv << cell;
    csv.end_row();
    csv << 0.1;
    for (std::size_t i = 1; i < kAwkward.size(); ++i) csv << static_cast<int>(i);
    csv.end_row();
    csv.close();
  }
  const ResultsTable t = ResultsTable::from_csv(test::read_file(dir_ / "t.csv"));
  EXPECT_EQ(t.header, header);
  ASSERT_EQ(t.rows.size(), 2u);
  EXPECT_EQ(t.rows[0], kAwkward);
  EXPECT_EQ(*t.number(1, "plain"), 0.1);
  EXPECT_EQ(*t.number(1, "a,b"), 1.0);
  EXPECT_EQ(ResultsTable::from_csv(t.to_csv()).rows, t.rows);
  EXPECT_EQ(t.to_csv(), test::read_file(dir_ / "t.csv"));
}

TEST_F(Csv, TheJournalKeepsAwkwardCellsAndDropsARowCutShort) {
  const fs::path path = dir_ / "journal.csv";
  const std::vector<JournalInput> inputs{{"experiment", "/x/e.yaml", "1"}, program_input()};
  const std::vector<std::string> header{"planner_options", "note"};
  {
    Journal j(path, inputs, header);
    j.append("p,0", {"a=1, b=2", "say \"hi\"\nthere"});
    j.append("p1", {"", ","});
  }
  { std::ofstream(path, std::ios::app) << "p2,\"cut\nshort"; }  // a write cut short in a quoted cell
  Journal j(path, inputs, header);
  ASSERT_EQ(j.done().size(), 2u);
  EXPECT_EQ(j.done().at("p,0"), (std::vector<std::string>{"a=1, b=2", "say \"hi\"\nthere"}));
  EXPECT_EQ(j.done().at("p1"), (std::vector<std::string>{"", ","}));
  EXPECT_EQ(test::read_file(path).find("cut"), std::string::npos) << "the partial line is gone";
}

TEST_F(Csv, TheJournalRefusesChangedInputsNamingThem) {
  const fs::path path = dir_ / "journal.csv";
  const std::vector<std::string> header{"v"};
  const std::vector<JournalInput> inputs{{"experiment", "/x/e.yaml", "1"}, {"scenario", "/x/s.yaml", "2"},
                                         program_input()};
  { Journal j(path, inputs, header); }
  auto changed = inputs;
  changed[1].fingerprint = "3";
  try {
    Journal j(path, changed, header);
    FAIL() << "a changed scenario was not refused";
  } catch (const JournalMismatch& e) {
    EXPECT_NE(std::string(e.what()).find("/x/s.yaml changed"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("--restart"), std::string::npos) << e.what();
  }
  auto other = inputs;
  other[0] = {"experiment", "/x/other.yaml", "1"};
  EXPECT_THROW(Journal(path, other, header), JournalMismatch);
  auto program = inputs;
  program[2] = {"pedilab", "pedilab 9.9.9 commit abc", "4"};
  try {
    Journal j(path, program, header);
    FAIL() << "another pedilab was not refused";
  } catch (const JournalMismatch& e) {
    EXPECT_NE(std::string(e.what()).find("another pedilab"), std::string::npos) << e.what();
  }
  EXPECT_THROW(Journal(path, inputs, {"w"}), JournalMismatch);  // other columns
  EXPECT_NO_THROW(Journal(path, inputs, header));
}

}  // namespace
}  // namespace pedilab

#pragma once
// The report's sections made from the results alone, one file each: reports/sections/<name>_section.cpp
// defines `ReportSectionEntry <name>_section()`, and the build lists every such file
// (cmake/EntryList.cmake), so adding a section is adding its file. The report writer walks them
// after the full tables, by rank, then name; a section with nothing to show returns none.

#include <filesystem>
#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "reports/report/document.hpp"
#include "reports/report/results_table.hpp"

namespace pedilab {

struct ReportSection {
  std::string title;
  Document body;  // images relative to the report folder
};

struct SectionInput {
  const ResultsTable& results;  // the comparison's rows (a study's candidates have their own section)
  std::filesystem::path folder;  // the report folder: a section's plots go under folder/figures/<name>
};

struct ReportSectionEntry {
  std::string name;  // its file is <name>_section.cpp
  int rank = 0;      // lower first
  std::function<std::optional<ReportSection>(const SectionInput&)> make;
};

// Every section, in the writer's order. Throws std::logic_error if an entry's name is not its file's.
const std::vector<ReportSectionEntry>& report_section_entries();

}  // namespace pedilab

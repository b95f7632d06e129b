#pragma once
// The report's sections after the full tables, one file each: reports/sections/<name>_section.cpp
// defines `ReportSectionEntry <name>_section()`, and the build lists every such file
// (cmake/EntryList.cmake), so adding a section is adding its file. The report writer walks them by
// rank, then name; a section with nothing to show returns none. A section reads the results
// (results.csv's rows) and, where the run had them, the robustness trials and the tuning study.

#include <filesystem>
#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "reports/report/document.hpp"
#include "reports/report/results_table.hpp"
#include "reports/robustness/robustness_results.hpp"
#include "reports/study/study_outcome.hpp"

namespace pedilab {

struct ReportSection {
  std::string title;
  Document body;  // images relative to the report folder
};

struct SectionInput {
  const ResultsTable& results;  // the comparison's rows (a study's candidates have their own section)
  std::filesystem::path folder;  // the report folder: a section's plots go under folder/figures/<name>
  const RobustnessResults* robustness = nullptr;  // the robustness trials, if the run had them
  const StudyOutcome* study = nullptr;            // the tuning study, if the run had one
};

struct ReportSectionEntry {
  std::string name;  // its file is <name>_section.cpp
  int rank = 0;      // lower first
  std::function<std::optional<ReportSection>(const SectionInput&)> make;
};

// Every section, in the writer's order. Throws std::logic_error if an entry's name is not its file's.
const std::vector<ReportSectionEntry>& report_section_entries();

}  // namespace pedilab

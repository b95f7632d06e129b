#pragma once
// The comparison report of an experiment run: report.md (images beside it) and a self-contained
// report.html (images embedded), with the comparison tables, the figures, the study, and what a
// reader needs to reproduce the run (machine, commit, dependency versions, the experiment file).

#include <filesystem>
#include <string>
#include <utility>
#include <vector>

#include "reports/report/document.hpp"
#include "reports/report/results_table.hpp"

namespace pedilab {

// How a planner's many points are summarised in one cell.
enum class Aggregate { Max, Min, Median, Sum };

struct TableColumn {
  std::string column;  // a results.csv column
  std::string title;
  Aggregate aggregate = Aggregate::Max;
  double scale = 1.0;  // e.g. 1e3 for m -> mm
  std::string unit;
};

struct ReportSection {
  std::string title;
  Document body;  // images relative to the report folder
};

struct ReportInput {
  std::string title;
  std::string description;
  ResultsTable results;
  std::vector<TableColumn> comparison;  // the columns of the comparison tables (present ones only)
  std::vector<ReportSection> sections;  // figures, study
  std::vector<std::pair<std::string, std::string>> environment;
  std::string experiment_file_name;
  std::string experiment_text;
};

struct RenderedReport {
  std::string markdown;
  std::string html;  // self-contained: images read from `folder` and embedded
};

RenderedReport render_report(const std::filesystem::path& folder, const ReportInput& input);

// Per-planner and per planner x scenario summaries of `columns` (those present in `results`).
void add_comparison_tables(Document& doc, const ResultsTable& results,
                           const std::vector<TableColumn>& columns);

}  // namespace pedilab

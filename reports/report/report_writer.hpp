#pragma once
// The comparison report of an experiment run: report.md (images beside it) and a self-contained
// report.html (images embedded), with the comparison tables, the figures, the study, and what a
// reader needs to reproduce the run (machine, commit, dependency versions, the experiment file).

#include <filesystem>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "reports/report/document.hpp"
#include "reports/report/report_sections.hpp"
#include "reports/report/results_table.hpp"
#include "reports/report/table_column.hpp"

namespace pedilab {

// The report leads with the answer: the summary figure, the headline table, the cross-checks'
// agreement with bcr and the list of variants; then the paper's figures, the full tables, the
// sections (report_sections.hpp: tick latency, driven margin, robustness, study) and what
// reproducing the run takes.
struct ReportInput {
  std::string title;
  std::string description;
  ResultsTable results;
  Document summary;                      // the summary figure (images relative to the report folder)
  std::vector<TableColumn> headline;     // the headline table's columns (present ones only)
  Document agreement;                    // the cross-check solvers against bcr (empty: none ran)
  std::vector<ReportSection> figures;    // the paper's figures, in the paper's order
  std::vector<TableColumn> comparison;   // the columns of the full tables (present ones only)
  std::optional<RobustnessResults> robustness;  // for the robustness section
  std::optional<StudyOutcome> study;            // for the study's section
  std::vector<std::pair<std::string, std::string>> environment;
  std::string experiment_file_name;
  std::string experiment_text;
};

struct RenderedReport {
  std::string markdown;
  std::string html;  // self-contained: images read from `folder` and embedded
};

RenderedReport render_report(const std::filesystem::path& folder, const ReportInput& input);

// One item per planner variant: its name, family and options (results.csv's planner_options).
std::vector<std::string> planner_variant_items(const ResultsTable& results);

// One item per stabiliser variant that drove the rows: its name and options (stabiliser_options).
std::vector<std::string> stabiliser_variant_items(const ResultsTable& results);

// Per-planner and per planner x scenario summaries of `columns` (those present in `results`); per
// planner x stabiliser (x scenario) when several stabilisers drove the rows.
void add_comparison_tables(Document& doc, const ResultsTable& results,
                           const std::vector<TableColumn>& columns);

}  // namespace pedilab

#include "reports/report/report_writer.hpp"

#include <algorithm>
#include <limits>
#include <map>

#include <fmt/format.h>

#include "reports/report/against_defaults_table.hpp"
#include "reports/report/driven_summary_figure.hpp"
#include "reports/report/driven_table.hpp"
#include "reports/report/headline_table.hpp"
#include "reports/report/row_groups.hpp"
#include "reports/report/significant.hpp"

namespace pedilab {

namespace {

std::string summarise(const ResultsTable& t, const std::vector<std::size_t>& rows, const TableColumn& c) {
  const auto v = summarise_rows(t, rows, c);
  return v ? format_significant(*v, 4) : std::string("n/a");
}

// What the robot did, first: the driven table (driven_table.hpp), when a stage drove it.
void add_driven_table(Document& doc, const ResultsTable& results, const std::filesystem::path& folder) {
  const DrivenSummary summary = make_driven_summary(results);
  if (summary.variants.empty()) return;
  const HeadlineTable driven = driven_table(summary);
  doc.heading(2, "The driven robot");
  const bool ensemble = summary.ensemble;
  doc.paragraph(
      std::string("What the simulated robot did, per planner variant over all its points (the cross-check solvers "
                  "left out). A drive that did not end standing fell, stopped (IK failure, unsolved plan) or "
                  "diverged; its share is over every drive, with Wilson's 95 % interval. ") +
      (ensemble ? "Every point drove the experiment's ensemble of trials (trial i the same disturbance for every "
                  "variant); a mean is over the points of each point's mean over its trials that ended standing, "
                  "its interval from the points' own (95 %, the trials' noise; the points taken as given). "
                : "Each point drove once, undisturbed: one sample of a chaotic simulation, so no interval is shown "
                  "for the means (an experiment's ensemble: block gives them). ") +
      "A value is bold only where it is the best and paired tests, Holm-corrected over the column's comparisons "
      "(p < 0.05), say it differs from every other row: exact McNemar on the same drives for the share, a paired t "
      "test over the shared points for a mean. The plan-level comparison (a perfect robot) follows.");
  doc.table(driven.header, driven.rows);
  if (const auto image = plot_driven_summary(summary, folder)) {
    doc.image(*image, ensemble ? "The driven robot per variant: each value with its 95 % interval (the table's)."
                               : "The driven robot per variant (one drive per point: no interval for the means).");
  }
  const HeadlineTable against = make_against_defaults_table(results);
  if (against.rows.empty()) return;
  doc.heading(3, "Each variant against its defaults");
  doc.paragraph(
      "What a variant's options (a tuned instance's) changed on the robot, against the same planner at its "
      "registered defaults on the same drives (the same point and trial). The fall-or-stop shares are over every "
      "drive; the discordant trials are those where only one of the two did not end standing, tested with exact "
      "McNemar. The capture margin p5's difference is over the points both ran (each point's mean over its trials "
      "that ended standing), with its 95 % t interval and a paired t-test. Each test column is Holm-corrected over "
      "the table's rows; bold where the corrected p is below 0.05. Which motions the tuner saw is the tuning "
      "study's (its report); a difference measured on them is not a held-out one.");
  doc.table(against.header, against.rows);
}

}  // namespace

void add_comparison_tables(Document& doc, const ResultsTable& results, const std::vector<TableColumn>& columns) {
  std::vector<TableColumn> present;
  for (const auto& c : columns) {
    if (results.column(c.column)) present.push_back(c);
  }
  const RowGrouping grouping(results);
  std::vector<std::string> header{grouping.heading(), "points"};
  for (const auto& c : present) {
    header.push_back(column_heading(c));
  }
  // Group by planner (x stabiliser, when several drove the rows; in order of first appearance),
  // then by that x scenario.
  std::vector<std::string> planners;
  std::map<std::string, std::vector<std::size_t>> by_planner;
  std::vector<std::pair<std::string, std::string>> pairs;
  std::map<std::pair<std::string, std::string>, std::vector<std::size_t>> by_pair;
  for (std::size_t r = 0; r < results.rows.size(); ++r) {
    const std::string p = grouping.label(results, r);
    const std::string& s = results.text(r, "scenario");
    if (!by_planner.count(p)) planners.push_back(p);
    by_planner[p].push_back(r);
    if (!by_pair.count({p, s})) pairs.emplace_back(p, s);
    by_pair[{p, s}].push_back(r);
  }
  std::vector<std::vector<std::string>> rows;
  for (const auto& p : planners) {
    std::vector<std::string> row{p, std::to_string(by_planner[p].size())};
    for (const auto& c : present) row.push_back(summarise(results, by_planner[p], c));
    rows.push_back(row);
  }
  doc.heading(3, grouping.by_stabiliser ? "By planner and stabiliser, over all their points"
                                        : "By planner, over all its points");
  doc.table(header, rows);
  rows.clear();
  header[0] = grouping.heading() + " / scenario";
  for (const auto& [p, s] : pairs) {
    std::vector<std::string> row{p + " / " + s, std::to_string(by_pair[{p, s}].size())};
    for (const auto& c : present) row.push_back(summarise(results, by_pair[{p, s}], c));
    rows.push_back(row);
  }
  doc.heading(3, grouping.by_stabiliser ? "By planner, stabiliser and scenario, over the variations"
                                        : "By planner and scenario, over the variations");
  doc.table(header, rows);
}

std::vector<std::string> planner_variant_items(const ResultsTable& results) {
  std::vector<std::string> names;
  std::map<std::string, std::string> family;
  std::map<std::string, std::vector<std::string>> options;  // the distinct option sets, in order
  for (std::size_t r = 0; r < results.rows.size(); ++r) {
    const std::string& p = results.text(r, "planner");
    if (!family.count(p)) {
      names.push_back(p);
      family[p] = results.text(r, "family");
    }
    const std::string& o = results.text(r, "planner_options");
    auto& seen = options[p];
    if (std::find(seen.begin(), seen.end(), o) == seen.end()) seen.push_back(o);
  }
  std::vector<std::string> items;
  for (const std::string& p : names) {
    std::vector<std::string> shown;
    for (const std::string& o : options[p]) shown.push_back(o.empty() ? "the registered defaults" : o);
    items.push_back(fmt::format("{} ({}): {}", p, family[p].empty() ? "family unknown" : family[p],
                                fmt::join(shown, "; ")));
  }
  return items;
}

std::vector<std::string> stabiliser_variant_items(const ResultsTable& results) {
  std::vector<std::string> items;
  for (const std::string& name : stabilisers_of(results)) {
    for (std::size_t r = 0; r < results.rows.size(); ++r) {
      if (results.text(r, "stabiliser") != name) continue;
      const std::string& o = results.text(r, "stabiliser_options");
      items.push_back(fmt::format("{}: {}", name, o.empty() ? "the registered defaults" : o));
      break;
    }
  }
  return items;
}

RenderedReport render_report(const std::filesystem::path& folder, const ReportInput& in) {
  Document doc;
  doc.heading(1, in.title);
  if (!in.description.empty()) doc.paragraph(in.description);
  doc.paragraph(fmt::format("{} points compared; every point (with the study's) is in results.csv beside this "
                            "report.", in.results.rows.size()));
  add_driven_table(doc, in.results, folder);
  doc.heading(2, "Summary: plan time against the integrated ZMP violation");
  Document::append(doc, in.summary);
  doc.heading(2, "Headline comparison");
  const HeadlineTable headline = make_headline_table(in.results, in.headline);
  const std::vector<std::string> stabilisers = stabilisers_of(in.results);
  const std::string rows =
      stabilisers.size() > 1
          ? fmt::format("One row per planner variant and stabiliser ({}), over all its points (scenarios and "
                        "variations; the plan's and the whole-body check's columns do not depend on the stabiliser)",
                        fmt::join(stabilisers, ", "))
      : stabilisers.size() == 1
          ? fmt::format("One row per planner variant, over all its points (scenarios and variations), driven with the "
                        "stabiliser {}", stabilisers.front())
          : std::string("One row per planner variant, over all its points (scenarios and variations)");
  doc.paragraph("The plans, as a perfect robot would follow them (LIPM and inverse-dynamics figures; what the driven "
                "robot did is above). " + rows + "; the cross-check solvers are in their own table below. Three "
                "significant digits, 0 below 1e-9; the best value of each column in bold (none where all agree): these "
                "figures are computed, not sampled, apart from the plan time, a timing of this machine.");
  doc.table(headline.header, headline.rows);
  if (!in.agreement.empty()) {
    doc.heading(2, "Cross-check solvers: agreement with bcr");
    Document::append(doc, in.agreement);
  }
  doc.heading(2, "Planner variants");
  doc.list(planner_variant_items(in.results));
  if (const auto items = stabiliser_variant_items(in.results); !items.empty()) {
    doc.heading(2, "Stabilisers");
    doc.paragraph("The balance stabiliser between the plan and the whole-body IK in every driven stage, each with its "
                  "options as changed from the registered defaults (by robot.yaml's stabiliser.options or the "
                  "experiment's variant).");
    doc.list(items);
  }
  for (const ReportSection& section : in.figures) {
    doc.heading(2, section.title);
    Document::append(doc, section.body);
  }
  doc.heading(2, "Comparison: full tables");
  add_comparison_tables(doc, in.results, in.comparison);
  const SectionInput input{in.results, folder, in.robustness ? &*in.robustness : nullptr,
                           in.study ? &*in.study : nullptr};
  for (const ReportSectionEntry& entry : report_section_entries()) {
    if (std::optional<ReportSection> section = entry.make(input)) {
      doc.heading(2, section->title);
      Document::append(doc, section->body);
    }
  }
  doc.heading(2, "Reproducing this run");
  std::vector<std::vector<std::string>> env;
  for (const auto& [k, v] : in.environment) env.push_back({k, v});
  doc.table({"item", "value"}, env);
  doc.paragraph(fmt::format("The experiment file ({}):", in.experiment_file_name));
  doc.code(in.experiment_text);
  return {doc.markdown(), doc.html(folder, in.title)};
}

}  // namespace pedilab

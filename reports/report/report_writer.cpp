#include "reports/report/report_writer.hpp"

#include <algorithm>
#include <limits>
#include <map>

#include <fmt/format.h>

namespace pedilab {

namespace {

std::string aggregate_name(Aggregate a) {
  switch (a) {
    case Aggregate::Max: return "max";
    case Aggregate::Min: return "min";
    case Aggregate::Median: return "median";
    case Aggregate::Sum: return "total";
  }
  return "";
}

std::string summarise(const ResultsTable& t, const std::vector<std::size_t>& rows, const TableColumn& c) {
  std::vector<double> values;
  for (std::size_t r : rows) {
    if (auto v = t.number(r, c.column)) values.push_back(*v * c.scale);
  }
  if (values.empty()) return "n/a";
  double out = 0.0;
  switch (c.aggregate) {
    case Aggregate::Max: out = *std::max_element(values.begin(), values.end()); break;
    case Aggregate::Min: out = *std::min_element(values.begin(), values.end()); break;
    case Aggregate::Sum:
      for (double v : values) out += v;
      break;
    case Aggregate::Median: {
      std::sort(values.begin(), values.end());
      const std::size_t n = values.size();
      out = n % 2 ? values[n / 2] : 0.5 * (values[n / 2 - 1] + values[n / 2]);
      break;
    }
  }
  return fmt::format("{:.4g}", out);
}

}  // namespace

void add_comparison_tables(Document& doc, const ResultsTable& results, const std::vector<TableColumn>& columns) {
  std::vector<TableColumn> present;
  for (const auto& c : columns) {
    if (results.column(c.column)) present.push_back(c);
  }
  std::vector<std::string> header{"planner", "points"};
  for (const auto& c : present) {
    header.push_back(fmt::format("{} [{}{}]", c.title, c.unit, c.unit.empty() ? aggregate_name(c.aggregate)
                                                                             : ", " + aggregate_name(c.aggregate)));
  }
  // Group by planner (in order of first appearance), then by planner x scenario.
  std::vector<std::string> planners;
  std::map<std::string, std::vector<std::size_t>> by_planner;
  std::vector<std::pair<std::string, std::string>> pairs;
  std::map<std::pair<std::string, std::string>, std::vector<std::size_t>> by_pair;
  for (std::size_t r = 0; r < results.rows.size(); ++r) {
    const std::string& p = results.text(r, "planner");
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
  doc.heading(3, "By planner, over all its points");
  doc.table(header, rows);
  rows.clear();
  header[0] = "planner / scenario";
  for (const auto& [p, s] : pairs) {
    std::vector<std::string> row{p + " / " + s, std::to_string(by_pair[{p, s}].size())};
    for (const auto& c : present) row.push_back(summarise(results, by_pair[{p, s}], c));
    rows.push_back(row);
  }
  doc.heading(3, "By planner and scenario, over the variations");
  doc.table(header, rows);
}

RenderedReport render_report(const std::filesystem::path& folder, const ReportInput& in) {
  Document doc;
  doc.heading(1, in.title);
  if (!in.description.empty()) doc.paragraph(in.description);
  doc.paragraph(fmt::format("{} points compared; every point (with the study's) is in results.csv beside this "
                            "report.", in.results.rows.size()));
  doc.heading(2, "Comparison");
  add_comparison_tables(doc, in.results, in.comparison);
  for (const ReportSection& section : in.sections) {
    doc.heading(2, section.title);
    Document::append(doc, section.body);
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

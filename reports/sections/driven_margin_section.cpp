// The driven ZMP margin per planner: for each stage that drove the robot (drive, drive_online) the
// least signed distance of the measured centre of pressure to the planned support region on every
// point (scenario, variation), drives that fell marked apart, and per planner the least and the
// median of those minima. Made from results.csv's S.zmp_margin_min (an ensemble's: the mean over
// the trials that ended standing) and the stage's outcome (driven_outcome.hpp) alone; none when no
// stage drove.
#include <algorithm>
#include <vector>

#include <fmt/format.h>

#include "reports/gnuplot.hpp"
#include "reports/report/driven_outcome.hpp"
#include "reports/report/report_sections.hpp"
#include "reports/report/row_groups.hpp"
#include "reports/report/significant.hpp"

namespace pedilab {

namespace {

struct PlannerMargins {
  std::string label;
  std::vector<double> stood, fell;  // each point's least margin [m]
};

std::vector<PlannerMargins> margins_of(const ResultsTable& results, const std::string& stage) {
  std::vector<PlannerMargins> out;
  const RowGrouping grouping(results);
  for (std::size_t r = 0; r < results.rows.size(); ++r) {
    const std::optional<double> margin = results.number(r, stage + ".zmp_margin_min");
    if (!margin) continue;  // the drive diverged before it was measured
    const std::string label = grouping.label(results, r);
    auto it = std::find_if(out.begin(), out.end(), [&](const PlannerMargins& p) { return p.label == label; });
    if (it == out.end()) it = out.insert(out.end(), PlannerMargins{label, {}, {}});
    const auto outcome = driven_outcome(results, r, stage);
    (outcome && outcome->not_standing > 0 ? it->fell : it->stood).push_back(*margin);
  }
  return out;
}

double median(std::vector<double> v) {
  std::sort(v.begin(), v.end());
  const std::size_t n = v.size();
  return n % 2 ? v[n / 2] : 0.5 * (v[n / 2 - 1] + v[n / 2]);
}

// The table: a row per planner (x stabiliser ...), per stage its points, falls, least and median.
std::vector<std::vector<std::string>> table_rows(
    const std::vector<std::pair<std::string, std::vector<PlannerMargins>>>& stages) {
  std::vector<std::vector<std::string>> rows;
  std::vector<std::string> labels;
  for (const auto& stage : stages) {
    for (const PlannerMargins& p : stage.second) {
      if (std::find(labels.begin(), labels.end(), p.label) == labels.end()) labels.push_back(p.label);
    }
  }
  for (const std::string& label : labels) {
    std::vector<std::string> row{label};
    for (const auto& stage : stages) {
      const auto p = std::find_if(stage.second.begin(), stage.second.end(),
                                  [&](const PlannerMargins& m) { return m.label == label; });
      if (p == stage.second.end()) {
        row.insert(row.end(), {"", ""});
        continue;
      }
      std::vector<double> all = p->stood;
      all.insert(all.end(), p->fell.begin(), p->fell.end());
      row.push_back(fmt::format("{} / {}", p->fell.size(), all.size()));
      row.push_back(format_significant(1e3 * *std::min_element(all.begin(), all.end())) + " / " +
                    format_significant(1e3 * median(all)));
    }
    rows.push_back(std::move(row));
  }
  return rows;
}

// One stage's plot: a column of points per planner, those that fell apart. Returns its image path.
std::string plot_stage(const std::string& stage, const std::vector<PlannerMargins>& planners,
                       const std::filesystem::path& folder) {
  std::string data, xtics;
  for (std::size_t i = 0; i < planners.size(); ++i) {
    for (double m : planners[i].stood) data += fmt::format("{},{},\n", i, 1e3 * m);
    for (double m : planners[i].fell) data += fmt::format("{},,{}\n", i, 1e3 * m);
    xtics += fmt::format("{}{} {}", i ? ", " : "", gnuplot_quoted(planners[i].label), i);
  }
  const std::string name = stage + "_zmp_margin";
  std::string gp = gnuplot_preamble(name + ".png", 1600, 750);
  gp += "$margins << EOD\n" + data + "EOD\n";
  gp += fmt::format("set xtics ({}) rotate by -60 font ',9'\nset xrange [-0.5:{}]\n"
                    "set ylabel 'least driven ZMP margin [mm]'\nset title '{}: measured CoP to the planned support "
                    "region, least per point (positive inside)'\n"
                    "set arrow from graph 0, first 0 to graph 1, first 0 nohead dt 2 lc rgb '#555555'\n",
                    xtics, static_cast<double>(planners.size()) - 0.5, stage);
  gp += "plot $margins using 1:2 with points pt 7 ps 1.2 lc rgb '#1f77b4' title 'ended standing', \\\n"
        "     $margins using 1:3 with points pt 2 ps 1.5 lw 2 lc rgb '#d62728' title 'fell'\n";
  run_gnuplot(folder, name, gp);
  return fmt::format("figures/driven_margin/{}.png", name);
}

std::optional<ReportSection> driven_margin(const SectionInput& in) {
  std::vector<std::pair<std::string, std::vector<PlannerMargins>>> stages;
  for (const std::string stage : kDrivenStages) {
    std::vector<PlannerMargins> planners = margins_of(in.results, stage);
    if (!planners.empty()) stages.emplace_back(stage, std::move(planners));
  }
  if (stages.empty()) return std::nullopt;
  ReportSection s;
  s.title = "Driven ZMP margin per planner";
  s.body.paragraph("The centre of pressure measured on the simulated robot (foot force sensors) against the support "
                   "region of the plan, at every point of the grid: its least signed distance (positive inside). It "
                   "counts a foot landing early or late against the plan's timing, so it measures the tracking of "
                   "the plan's contact schedule as well as balance.");
  if (is_ensemble(in.results, stages.front().first)) {
    s.body.paragraph("Each point drove an ensemble of trials: its value is the mean over the trials that ended "
                     "standing, and it is marked as fallen when some trial did not end standing.");
  }
  const auto folder = in.folder / "figures" / "driven_margin";
  std::filesystem::create_directories(folder);
  std::vector<std::string> headings{RowGrouping(in.results).heading()};
  for (const auto& [stage, planners] : stages) {
    s.body.image(plot_stage(stage, planners, folder), "least driven ZMP margin per point, " + stage);
    headings.push_back(stage + ": fell / points");
    headings.push_back(stage + ": least / median [mm]");
  }
  s.body.table(headings, table_rows(stages));
  return s;
}

}  // namespace

ReportSectionEntry driven_margin_section() { return {"driven_margin", 10, driven_margin}; }

}  // namespace pedilab

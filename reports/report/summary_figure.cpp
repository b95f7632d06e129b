#include "reports/report/summary_figure.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <optional>

#include <fmt/format.h>

#include "core/planning/planner_traits.hpp"
#include "reports/gnuplot.hpp"
#include "reports/report/driven_outcome.hpp"
#include "reports/report/row_groups.hpp"
#include "reports/report/significant.hpp"

namespace pedilab {

namespace {

// Values spanning more than this ratio get a log axis.
constexpr double kDecadesForLog = 100.0;

}  // namespace

std::string summary_violation_column(const ResultsTable& results) {
  for (const char* c : {"wb.zmp_violation_integral", "lipm.zmp_violation_integral"}) {
    if (results.column(c)) return c;
  }
  return "";
}

std::vector<SummaryPoint> summary_points(const ResultsTable& results) {
  const std::string violation = summary_violation_column(results);
  struct Sums {
    SummaryPoint point;
    double time = 0.0, violation = 0.0;
    int times = 0, violations = 0;
  };
  std::vector<Sums> sums;
  for (std::size_t r = 0; r < results.rows.size(); ++r) {
    const std::string& planner = results.text(r, "planner");
    auto it = std::find_if(sums.begin(), sums.end(), [&](const Sums& s) { return s.point.planner == planner; });
    if (it == sums.end()) {
      sums.push_back({});
      it = sums.end() - 1;
      it->point.planner = planner;
      it->point.family = results.text(r, "family");
    }
    if (const auto t = results.number(r, "lipm.plan_time_median_us")) {
      it->time += *t;
      ++it->times;
    }
    if (const std::optional<double> v = results.number(r, violation)) {
      it->violation += *v;
      ++it->violations;
    }
    const std::string& stabiliser = results.text(r, "stabiliser");
    auto& with = it->point.fell_with;
    if (any_not_standing(results, r) && std::find(with.begin(), with.end(), stabiliser) == with.end()) with.push_back(stabiliser);
    it->point.fell = !with.empty();
  }
  std::vector<SummaryPoint> out;
  for (Sums& s : sums) {
    if (s.times == 0 || s.violations == 0) continue;
    s.point.plan_time_us = s.time / static_cast<double>(s.times);
    s.point.violation = s.violation / static_cast<double>(s.violations);
    out.push_back(s.point);
  }
  return out;
}

namespace {

// The violation axis: logarithmic when the positive values span more than kDecadesForLog decades
// or some are zero; zeros then sit on a floor line a decade below the least positive value.
struct ViolationAxis {
  bool log = false;
  bool any_zero = false;
  double floor = 0.0;
};

ViolationAxis violation_axis(const std::vector<SummaryPoint>& points) {
  double positive_min = std::numeric_limits<double>::infinity(), positive_max = 0.0;
  for (const SummaryPoint& p : points) {
    if (p.violation >= kShownAsZero) {
      positive_min = std::min(positive_min, p.violation);
      positive_max = std::max(positive_max, p.violation);
    }
  }
  ViolationAxis a;
  a.any_zero = std::any_of(points.begin(), points.end(), [](const SummaryPoint& p) { return p.violation < kShownAsZero; });
  a.log = positive_max > 0.0 && (positive_max / positive_min > kDecadesForLog || a.any_zero);
  a.floor = a.log ? std::pow(10.0, std::floor(std::log10(positive_min)) - 1.0) : 0.0;
  return a;
}

// The points as inline data: plan time, violation (zeros on the floor), fell, zero, and per
// stabiliser whether the variant fell with it.
std::string summary_data(const std::vector<SummaryPoint>& points, const std::vector<std::string>& stabilisers,
                         const ViolationAxis& axis) {
  std::string gp = "$points << EOD\n";
  for (const SummaryPoint& p : points) {
    gp += fmt::format("{},{},{},{}", p.plan_time_us, axis.log && p.violation < kShownAsZero ? axis.floor : p.violation,
                      p.fell ? 1 : 0, p.violation < kShownAsZero ? 1 : 0);
    for (const std::string& st : stabilisers) {
      gp += std::find(p.fell_with.begin(), p.fell_with.end(), st) != p.fell_with.end() ? ",1" : ",0";
    }
    gp += "\n";
  }
  return gp + "EOD\n";
}

std::string summary_axes(const std::string& column, const ViolationAxis& axis) {
  std::string gp = "set logscale x\nset format x '%g'\n";
  gp += "set xlabel 'plan time per interval [us] (mean over the variant''s points of the median per point)'\n";
  gp += fmt::format("set ylabel '{} [mm s] (mean over the variant''s points)'\n", column);
  gp += fmt::format("set title 'plan time against the integrated ZMP violation ({}), one marker per planner variant'\n",
                    column);
  if (!axis.log) return gp + "set yrange [0:*]\n";
  gp += "set logscale y\nset format y '%g'\n";
  gp += fmt::format("set yrange [{}:*]\n", axis.floor / 2.0);
  if (axis.any_zero) {
    gp += fmt::format("set arrow from graph 0, first {0} to graph 1, first {0} nohead dt 2 lc rgb '#888888'\n"
                      "set label 'violation = 0 (drawn on this line)' at graph 0.01, first {1} left textcolor rgb '#555555'\n",
                      axis.floor, axis.floor * 1.4);
  }
  return gp;
}

// A marker per variant (filled for the planners, open for the cross-checks: bcr's problem by a
// generic solver, so they sit at bcr's violation), and rings where a variant fell.
std::string summary_plot(const std::vector<SummaryPoint>& points, const std::vector<std::string>& stabilisers) {
  static const int filled[] = {5, 7, 9, 11, 13, 15};
  static const int open[] = {4, 6, 8, 10, 12, 14};
  static const char* colours[] = {"#1f77b4", "#ff7f0e", "#2ca02c", "#d62728", "#9467bd",
                                  "#8c564b", "#e377c2", "#7f7f7f", "#bcbd22", "#17becf"};
  const std::string cross_check = kCrossCheckFamily;
  std::vector<std::string> plots;
  for (std::size_t i = 0; i < points.size(); ++i) {
    const bool is_cross_check = points[i].family == cross_check;
    plots.push_back(fmt::format("$points every ::{0}::{0} using 1:2 with points pt {1} ps 2 lw 2 lc rgb '{2}' title {3}",
                                i, is_cross_check ? open[i % 6] : filled[i % 6], colours[i % 10],
                                gnuplot_quoted(points[i].planner + (is_cross_check ? " (cross-check)" : ""))));
  }
  const bool any_fell = std::any_of(points.begin(), points.end(), [](const SummaryPoint& p) { return p.fell; });
  if (any_fell && stabilisers.size() > 1) {  // a ring per stabiliser the variant fell with
    static const char* rings[] = {"red", "#1f3fbf", "#2ca02c", "#9467bd", "#8c564b", "#e377c2"};
    for (std::size_t k = 0; k < stabilisers.size(); ++k) {
      plots.push_back(fmt::format("$points using 1:(column({}) > 0 ? column(2) : 1/0) with points pt 6 ps {} lw 3 "
                                  "lc rgb '{}' title {}",
                                  5 + k, 4.5 + 1.5 * static_cast<double>(k), rings[k % 6],
                                  gnuplot_quoted("fell or stopped with " + stabilisers[k])));
    }
  } else if (any_fell) {
    plots.push_back("$points using 1:(column(3) > 0 ? column(2) : 1/0) with points pt 6 ps 4.5 lw 3 lc rgb 'red' "
                    "title 'fell or stopped in a driven simulation'");
  }
  return fmt::format("plot {}\n", fmt::join(plots, ", \\\n     "));
}

// The caption's sentence on falls.
std::string falls_sentence(const ResultsTable& results, const std::vector<SummaryPoint>& points,
                           bool rings_by_stabiliser) {
  std::vector<std::string> fallers;
  for (const SummaryPoint& p : points) {
    if (!p.fell) continue;
    fallers.push_back(rings_by_stabiliser ? fmt::format("{} with {}", p.planner, fmt::join(p.fell_with, " and "))
                                          : p.planner);
  }
  if (!any_drive_stage(results)) return "No drive stage ran, so falls are not known.";
  if (fallers.empty()) return "No variant fell or stopped early in a driven simulation (in any trial).";
  if (rings_by_stabiliser) {
    return fmt::format("Ringed, one ring per stabiliser: fell or stopped early (IK failure, unsolved plan) in a driven "
                       "simulation (some trial) at some point with that stabiliser ({}). The plan time and the violation do not "
                       "depend on the stabiliser, so each variant has one marker.", fmt::join(fallers, "; "));
  }
  return fmt::format("Ringed in red: fell or stopped early (IK failure, unsolved plan) in a driven simulation (some "
                     "trial) at some point ({}).", fmt::join(fallers, ", "));
}

}  // namespace

Document summary_figure(const std::filesystem::path& report_folder, const ResultsTable& results) {
  Document doc;
  const std::string column = summary_violation_column(results);
  const std::vector<SummaryPoint> points = summary_points(results);
  if (points.empty()) {
    doc.paragraph("No summary figure: the results have no plan times or ZMP violation integrals.");
    return doc;
  }
  const auto folder = report_folder / "figures" / "summary";
  std::filesystem::create_directories(folder);
  const ViolationAxis axis = violation_axis(points);
  const std::vector<std::string> stabilisers = stabilisers_of(results);
  const std::string gp = gnuplot_preamble("summary.png", 1200, 750) + summary_data(points, stabilisers, axis) +
                         summary_axes(column, axis) + summary_plot(points, stabilisers);
  run_gnuplot(folder, "summary", gp);
  doc.image("figures/summary/summary.png",
            fmt::format("Plan time per interval against {} [mm s], each the mean over the variant's points (scenarios "
                        "and variations); lower left is better. Open markers: the cross-check solvers. {}{}",
                        column, falls_sentence(results, points, stabilisers.size() > 1),
                        axis.log && axis.any_zero ? fmt::format(" Variants with no violation at all are drawn on the "
                                                                "dashed line at {} mm s.", format_significant(axis.floor))
                                                  : std::string()));
  return doc;
}

}  // namespace pedilab

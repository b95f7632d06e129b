// The tick stage's section: per planner variant the control tick's latency distribution (p50,
// p99, p99.9, max on a log scale, the 1 ms deadline drawn), the deadline misses planning at the
// boundary and ahead, and what planning ahead costs in tracking. None without tick columns.
#include <algorithm>
#include <vector>

#include <fmt/format.h>

#include "reports/gnuplot.hpp"
#include "reports/report/report_sections.hpp"
#include "reports/report/row_groups.hpp"
#include "reports/report/significant.hpp"

namespace pedilab {

namespace {

// A variant's worst over its points (scenarios, variations): quantiles and maxima at their
// largest, misses and late plans summed, the tracking errors at their largest.
struct VariantTicks {
  std::string planner;
  std::vector<double> worst;  // per column of kWorst
  double misses = 0.0, ahead_misses = 0.0, ahead_late = 0.0;
};

constexpr const char* kWorst[] = {"tick.p50_us",          "tick.p99_us",          "tick.p999_us",
                                  "tick.max_us",          "tick.boundary_max_us", "tick.ahead_p999_us",
                                  "tick.ahead_max_us",    "tick.ahead_prediction_error", "tick.com_error_rms",
                                  "tick.ahead_com_error_rms", "tick.zmp_error_rms",   "tick.ahead_zmp_error_rms"};
constexpr std::size_t kColumns = std::size(kWorst);

std::vector<VariantTicks> variant_ticks(const ResultsTable& results) {
  std::vector<VariantTicks> out;
  const RowGrouping grouping(results);  // per planner x stabiliser when several drove the rows
  for (std::size_t r = 0; r < results.rows.size(); ++r) {
    if (!results.number(r, "tick.p50_us")) continue;  // the drive diverged
    const std::string name = grouping.label(results, r);
    auto it = std::find_if(out.begin(), out.end(), [&](const VariantTicks& v) { return v.planner == name; });
    if (it == out.end()) {
      out.push_back({name, std::vector<double>(kColumns, 0.0)});
      it = out.end() - 1;
    }
    for (std::size_t c = 0; c < kColumns; ++c) it->worst[c] = std::max(it->worst[c], results.number(r, kWorst[c]).value_or(0.0));
    it->misses += results.number(r, "tick.deadline_misses").value_or(0.0);
    it->ahead_misses += results.number(r, "tick.ahead_deadline_misses").value_or(0.0);
    it->ahead_late += results.number(r, "tick.ahead_late").value_or(0.0);
  }
  return out;
}

std::optional<ReportSection> tick_latency(const SectionInput& in) {
  const ResultsTable& results = in.results;
  if (!results.column("tick.p50_us")) return std::nullopt;
  const std::vector<VariantTicks> variants = variant_ticks(results);
  ReportSection s;
  s.title = "Control tick latency (1 ms deadline)";
  if (variants.empty()) {
    s.body.paragraph("The tick stage ran, but no drive produced tick times (every one diverged).");
    return s;
  }
  const auto figure = in.folder / "figures" / "tick";
  std::filesystem::create_directories(figure);
  std::string gp = gnuplot_preamble("tick_quantiles.png", 1200, 700);
  gp += "$ticks << EOD\n";
  for (std::size_t i = 0; i < variants.size(); ++i) {
    const VariantTicks& v = variants[i];
    gp += fmt::format("{},\"{}\",{},{},{},{}\n", i, v.planner, v.worst[0], v.worst[1], v.worst[2], v.worst[3]);
  }
  gp += "EOD\n";
  gp += "set logscale y\nset format y '%g'\nset ylabel 'tick time [us] (controller only, the simulator excluded)'\n"
        "set xtics rotate by -40\nset xrange [-0.5:*]\nset key top left\n"
        "set title 'online control loop: the time of each 1 ms tick, per planner (x stabiliser), worst over its "
        "points'\n"
        "set arrow from graph 0, first 1000 to graph 1, first 1000 nohead dt 2 lw 2 lc rgb '#d62728'\n"
        "set label '1 ms deadline' at graph 0.99, first 1300 right textcolor rgb '#d62728'\n";
  gp += "plot $ticks using 1:3:xtic(2) with linespoints pt 7 lw 2 title 'p50', \\\n"
        "     $ticks using 1:4 with linespoints pt 5 lw 2 title 'p99', \\\n"
        "     $ticks using 1:5 with linespoints pt 9 lw 2 title 'p99.9', \\\n"
        "     $ticks using 1:6 with linespoints pt 13 lw 2 title 'max'\n";
  run_gnuplot(figure, "tick_quantiles", gp);
  std::vector<std::vector<std::string>> rows;
  for (const VariantTicks& v : variants) {
    const auto us = [&](std::size_t c) { return format_significant(v.worst[c]); };
    const auto mm = [&](std::size_t c) { return format_significant(1e3 * v.worst[c]); };
    rows.push_back({v.planner, us(0), us(1), us(2), us(3), fmt::format("{:g}", v.misses), us(4), us(5), us(6),
                    fmt::format("{:g}", v.ahead_misses), fmt::format("{:g}", v.ahead_late), mm(7),
                    mm(8) + " / " + mm(9), mm(10) + " / " + mm(11)});
  }
  s.body.paragraph(
      "Each point's motion driven online on the simulated robot, every 1 ms control tick timed on a monotonic clock "
      "without the simulator's step: the estimate, at an interval boundary the plan of the next interval, the "
      "stabiliser's correction (closed loop), the warm-started IK step and the joint references. Planning at the "
      "boundary, a planner slower than the period misses the deadline at every boundary; planning ahead, the next "
      "interval is planned in a second thread from the predicted state (the plan's end) and the boundary tick only "
      "picks it up; a plan not ready there is waited for (late, a miss). Planning ahead costs tracking: the state the "
      "plan starts from is the prediction, not the measurement. Timings depend on this machine and its load (see the "
      "environment below).");
  s.body.table({RowGrouping(results).heading(), "p50 [us]", "p99 [us]", "p99.9 [us]", "max [us]", "misses",
                "boundary max [us]", "ahead p99.9 [us]", "ahead max [us]", "ahead misses", "ahead late",
                "prediction error [mm]", "COM error RMS boundary / ahead [mm]", "ZMP error RMS boundary / ahead [mm]"},
               rows);
  s.body.image("figures/tick/tick_quantiles.png", "tick time quantiles per planner, log scale, the 1 ms deadline dashed");
  return s;
}

}  // namespace

ReportSectionEntry tick_latency_section() { return {"tick_latency", 20, tick_latency}; }

}  // namespace pedilab

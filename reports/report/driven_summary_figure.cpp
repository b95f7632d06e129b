#include "reports/report/driven_summary_figure.hpp"

#include <fmt/format.h>

#include "reports/gnuplot.hpp"

namespace pedilab {

namespace {

// The panels, by the driven table's column: the fall share (no metric) and these metrics.
constexpr const char* kPanelMetrics[] = {"capture_margin_p5", "touchdown_error_mean"};
constexpr const char* kStageColours[] = {"#1f77b4", "#d62728"};

bool in_panel(const DrivenColumnValues& c, const char* metric) {
  return metric ? c.metric && c.metric->metric == metric : !c.metric;
}

// One panel's data blocks (one per stage) and plot command.
std::string panel(const DrivenSummary& s, const char* metric, std::size_t stages, const std::string& block) {
  std::string gp, plots, ylabel;
  std::size_t k = 0;
  for (const DrivenColumnValues& c : s.columns) {
    if (!in_panel(c, metric)) continue;
    ylabel = c.metric ? fmt::format("{} [{}]", c.metric->title, c.metric->unit) : "did not end standing [%]";
    const double offset = stages > 1 ? (static_cast<double>(k) - 0.5 * static_cast<double>(stages - 1)) * 0.25 : 0.0;
    std::string data;
    for (std::size_t v = 0; v < c.cells.size(); ++v) {
      const DrivenCell& cell = c.cells[v];
      if (!cell.value) continue;
      const auto [low, high] = cell.interval.value_or(std::make_pair(*cell.value, *cell.value));
      data += fmt::format("{},{},{},{}\n", static_cast<double>(v) + offset, *cell.value, low, high);
    }
    ++k;
    if (data.empty()) continue;  // nothing measured at this stage (every trial fell)
    const std::string name = fmt::format("${}{}", block, k);
    gp += name + " << EOD\n" + data + "EOD\n";
    plots += fmt::format("{}{} using 1:2:3:4 with yerrorbars pt 7 ps 1 lw 1.5 lc rgb '{}' title {}",
                         plots.empty() ? "" : ", ", name, kStageColours[(k - 1) % 2], gnuplot_quoted(c.stage));
  }
  if (plots.empty()) {  // an empty panel, said so (gnuplot refuses a plot without a point)
    return fmt::format("set ylabel {}\nset label 1 'not measured: no trial ended standing' at graph 0.5, 0.5 center\n"
                       "plot 0 lc rgb 'white' notitle\nunset label 1\n", gnuplot_quoted(ylabel));
  }
  return gp + fmt::format("set ylabel {}\nplot {}\n", gnuplot_quoted(ylabel), plots);
}

}  // namespace

std::optional<std::string> plot_driven_summary(const DrivenSummary& s, const std::filesystem::path& folder) {
  if (s.variants.empty()) return std::nullopt;
  std::size_t stages = 0;
  for (const DrivenColumnValues& c : s.columns) stages += c.metric ? 0 : 1;
  std::string xtics;
  for (std::size_t v = 0; v < s.variants.size(); ++v) {
    xtics += fmt::format("{}{} {}", v ? ", " : "", gnuplot_quoted(s.variants[v]), v);
  }
  const std::filesystem::path figures = folder / "figures" / "driven";
  std::filesystem::create_directories(figures);
  const std::string name = "driven_summary";
  std::string gp = gnuplot_preamble(name + ".png", 1600, 1400);
  // Equal plot areas, the room for the variants' labels below the last.
  gp += "set multiplot layout 3,1 margins 0.07,0.98,0.2,0.95 spacing 0,0.03 title 'The driven robot per variant: the "
        "mean (or share) and its 95 % interval'\n";
  gp += fmt::format("set xrange [-0.5:{}]\nset key inside top left\n", static_cast<double>(s.variants.size()) - 0.5);
  gp += "set xtics ('' 0)\n";  // labels on the last panel only
  gp += panel(s, nullptr, stages, "share");
  int block = 0;
  for (const char* metric : kPanelMetrics) {
    if (++block == static_cast<int>(std::size(kPanelMetrics))) {
      gp += fmt::format("set xtics ({}) rotate by 60 right font ',9'\n", xtics);
    }
    gp += panel(s, metric, stages, fmt::format("m{}_", block));
  }
  gp += "unset multiplot\n";
  run_gnuplot(figures, name, gp);
  return "figures/driven/" + name + ".png";
}

}  // namespace pedilab

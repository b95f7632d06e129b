// Fig. 10: the inverse-dynamics ZMP deviation as the interval length T sweeps (0.6 ... 0.9 in the paper).
#include <fstream>

#include <fmt/format.h>

#include "core/metrics/margin_profile.hpp"
#include "core/metrics/plan_metrics.hpp"
#include "experiments/run/figures/whole_body/checked_case.hpp"
#include "reports/gnuplot.hpp"
#include "reports/report/significant.hpp"

namespace pedilab {

namespace {

FigureSection draw_fig10(const FigureCase& c, const FigureContext& context) {
  const auto folder = context.report_folder / "figures" / "fig10";
  std::filesystem::create_directories(folder);
  const Scenario& base = context.spec->scenario_named(c.scenario);
  std::string plots;
  std::vector<std::vector<std::string>> rows;
  for (std::size_t i = 0; i < c.sweep.size(); ++i) {
    IntervalOverrides o;
    o.T = c.sweep[i];
    const CheckedCase checked = check_case(context, c.planner, base.with_defaults(o));
    // The paper normalises time by 4 T (its walk has four steps of T).
    const double scale = 4.0 * c.sweep[i];
    const std::string name = fmt::format("deviation_{:02d}.csv", i);
    std::string csv = "s,dx,dy\n";
    const auto& zmp = checked.result.dynamics.zmp;
    for (std::size_t k = 0; k < checked.targets.size(); ++k) {
      if (!checked.result.dynamics.zmp_defined[k]) continue;
      const Eigen::Vector2d d = zmp.col(static_cast<Eigen::Index>(k)) - checked.targets[k].zmp;
      csv += fmt::format("{},{},{}\n", checked.targets[k].t / scale, d.x(), d.y());
    }
    std::ofstream(folder / name) << csv;
    const WholeBodyMetrics& m = checked.result.metrics;
    const PlanMetrics lipm = compute_plan_metrics(checked.run.plans, context.settings.sole);
    rows.push_back({fmt::format("{}", c.sweep[i]),
                    format_significant(kMillimetreSecondsPerMetreSecond * m.zmp_margin.violation_integral),
                    format_significant(kMillimetreSecondsPerMetreSecond * lipm.zmp_margin.violation_integral),
                    format_significant(m.zmp_margin.violation_time), format_significant(1e3 * m.zmp_error_max),
                    format_significant(1e3 * m.zmp_error_rms), format_significant(1e3 * m.zmp_margin.min),
                    checked.result.ik_ok() ? "yes" : "no"});
    plots += fmt::format("{}'{}' using 's':'{{AXIS}}' with lines lw 1.2 lc palette frac {} title 'T = {}'",
                         plots.empty() ? "" : ", \\\n     ", name, sweep_fraction(i, c.sweep.size()), c.sweep[i]);
  }
  std::string script = gnuplot_preamble("fig10_T.png", 1200, 900);
  script += "set key autotitle columnhead\nset palette defined (0 '#1f77b4', 1 '#d62728')\nunset colorbox\n"
            "set xrange [0:1]\n";
  script += fmt::format("set multiplot layout 2,1 title '{} / {}: inverse-dynamics ZMP minus planned ZMP (cf. Fig. 10)'\n",
                        c.scenario, c.planner);
  for (const char* axis : {"dx", "dy"}) {
    const std::string p = with_axis(plots, axis);
    script += fmt::format("set title '{0}-axis'\nset xlabel 't / 4T [1]'\nset ylabel 'ID ZMP - planned ZMP, {0} [m]'\n"
                          "plot {1}\n", axis[1], p);
  }
  script += "unset multiplot\n";
  run_gnuplot(folder, "fig10_T", script);
  FigureSection s;
  s.title = fmt::format("Fig. 10: the ZMP deviation as T varies ({} on {})", c.planner, c.scenario);
  s.body.paragraph("The inverse-dynamics ZMP minus the planned ZMP, with the time normalised by 4 T, for each interval "
                   "length T of the sweep (the stop intervals keep their own T). Restated with the continuous "
                   "metrics: the integrated depth of the ZMP outside the support region (wb.zmp_violation_integral "
                   "of the inverse-dynamics ZMP, lipm.zmp_violation_integral of the planned one, mm s) against T, "
                   "beside the paper's pointwise error.");
  s.body.table({"T [s]", "ID ZMP violation [mm s]", "LIPM ZMP violation [mm s]", "ID time outside [s]",
                "ZMP error max [mm]", "RMS [mm]", "least margin [mm]", "IK reached all"},
               rows);
  s.body.image("figures/fig10/fig10_T.png", "ZMP deviation against t / 4T (cf. Fig. 10)");
  return s;
}

}  // namespace

FigureEntry fig10_figure() { return {"fig10", "T", "whole-body", draw_fig10}; }

}  // namespace pedilab

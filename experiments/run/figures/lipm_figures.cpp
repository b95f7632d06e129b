// The figures on the mass-concentrated model: Fig. 6 and Fig. 12 (the planned COM, ZMP and feet
// against t and on the xy-plane) and Fig. 16 (the COM-ZMP trajectory as beta sweeps across 1).
#include <fstream>

#include <fmt/format.h>

#include "core/planning/trajectory_sampling.hpp"
#include "experiments/output/plan_tables.hpp"
#include "experiments/run/figures/figure_registry.hpp"
#include "reports/gnuplot.hpp"
#include "reports/plan/plan_plots.hpp"

namespace pedilab {

namespace {

// Plans the case, writes trajectory.csv and intervals.csv under figures/<key>/ and plots them.
void plot_planned_motion(const FigureCase& c, const FigureContext& context, const std::string& key,
                         const PlanFigureNames& names) {
  const Scenario& scenario = context.spec->scenario_named(c.scenario);
  const auto folder = context.report_folder / "figures" / key;
  std::filesystem::create_directories(folder);
  const PlanRun run = plan_case(context, c.planner, scenario);
  std::vector<TimedSample> samples;
  sample_plans(run.plans, context.spec->dt, context.settings.sole, samples);
  write_trajectory_csv(folder / "trajectory.csv", samples);
  write_intervals_csv(folder / "intervals.csv", run);
  plot_plan_figures(folder, run.plans, context.settings.sole, scenario.name + " / " + c.planner, names);
}

}  // namespace

FigureSection make_fig6(const FigureCase& c, const FigureContext& context) {
  plot_planned_motion(c, context, "fig6", {});
  FigureSection s;
  s.title = fmt::format("Fig. 6: the planned motion ({} on {})", c.planner, c.scenario);
  s.body.paragraph("COM, ZMP and both feet against time per axis, the desired COM goals marked; and the "
                   "xy-plane with the footprints (sole rectangles).");
  s.body.image("figures/fig6/plots/fig6_time.png", "COM, ZMP and feet against time (cf. Fig. 6)");
  s.body.image("figures/fig6/plots/fig12c_xy.png", "xy-plane (cf. Fig. 12c)");
  return s;
}

FigureSection make_fig12(const FigureCase& c, const FigureContext& context) {
  plot_planned_motion(c, context, "fig12", {"fig12ab_time", "Fig. 12a-b", "fig12c_xy", "Fig. 12c"});
  FigureSection s;
  s.title = fmt::format("Fig. 12: the COM and ZMP loci with varied steps ({} on {})", c.planner, c.scenario);
  s.body.paragraph("The paper's step-variation walk: the COM and ZMP (and both feet) in x and y against time, the "
                   "desired COM goals marked, and their loci on the xy-plane with the footprints.");
  s.body.image("figures/fig12/plots/fig12ab_time.png", "x and y against t (cf. Fig. 12a and 12b)");
  s.body.image("figures/fig12/plots/fig12c_xy.png", "COM and ZMP loci on the xy-plane (cf. Fig. 12c)");
  return s;
}

FigureSection make_fig16(const FigureCase& c, const FigureContext& context) {
  const Scenario& base = context.spec->scenario_named(c.scenario);
  const auto folder = context.report_folder / "figures" / "fig16";
  std::filesystem::create_directories(folder);
  constexpr double kWindow = 0.5;  // the paper shows t = 0 ... 0.5 s
  std::string plots;
  std::vector<std::vector<std::string>> rows;
  for (std::size_t i = 0; i < c.sweep.size(); ++i) {
    IntervalOverrides o;
    o.beta = c.sweep[i];
    const PlanRun run = plan_case(context, c.planner, base.with_defaults(o));
    std::vector<TimedSample> samples;
    sample_plans(run.plans, 0.002, context.settings.sole, samples);
    const std::string name = fmt::format("beta_{:02d}.csv", i);
    std::string csv = "t,com_x,com_y,zmp_x,zmp_y\n";
    for (const TimedSample& s : samples) {
      if (s.t > kWindow + 1e-12) break;
      csv += fmt::format("{},{},{},{},{}\n", s.t, s.plan.com.x(), s.plan.com.y(), s.plan.zmp.x(), s.plan.zmp.y());
    }
    std::ofstream(folder / name) << csv;
    const auto& first = run.plans.front().axes;
    rows.push_back({fmt::format("{}", c.sweep[i]), fmt::format("{:.2f}", 1e3 * first[1].planned.zmp_start),
                    fmt::format("{:.2f}", 1e3 * first[1].planned.zmp_end),
                    fmt::format("{:.2f}", 1e3 * first[1].planned.com_end),
                    fmt::format("{:.1f}", 1e3 * first[1].planned.velocity_end)});
    const double hue = c.sweep.size() > 1 ? static_cast<double>(i) / static_cast<double>(c.sweep.size() - 1) : 0.0;
    plots += fmt::format("{}'{}' using 't':'{{AXIS}}' with lines lw 1.5 lc palette frac {} title 'beta = {}'",
                         plots.empty() ? "" : ", \\\n     ", name, hue, c.sweep[i]);
  }
  std::string script = gnuplot_preamble("fig16_beta.png", 1200, 900);
  script += "set key autotitle columnhead\nset palette defined (0 '#1f77b4', 0.5 '#2ca02c', 1 '#d62728')\n"
            "unset colorbox\n";
  script += fmt::format("set multiplot layout 2,2 title '{} / {}: first {} s as beta varies (cf. Fig. 16)'\n",
                        c.scenario, c.planner, kWindow);
  for (const char* quantity : {"com_x", "zmp_x", "com_y", "zmp_y"}) {
    std::string p = plots;
    for (std::size_t at; (at = p.find("{AXIS}")) != std::string::npos;) p.replace(at, 6, quantity);
    script += fmt::format("set title '{0}'\nset xlabel 't [s]'\nset ylabel '{0} [m]'\nplot {1}\n", quantity, p);
  }
  script += "unset multiplot\n";
  run_gnuplot(folder, "fig16_beta", script);
  FigureSection s;
  s.title = fmt::format("Fig. 16: beta across 1 ({} on {})", c.planner, c.scenario);
  s.body.paragraph("The planned COM and ZMP in the first 0.5 s for each beta. The beta = 1 case uses the "
                   "note's beta = 1 form; it should sit between its neighbours with no qualitative change.");
  s.body.table({"beta", "first interval y.xZ0 [mm]", "y.xZT [mm]", "y.xGT [mm]", "y.vT [mm/s]"}, rows);
  s.body.image("figures/fig16/fig16_beta.png", "COM and ZMP for beta from the sweep (cf. Fig. 16)");
  return s;
}

}  // namespace pedilab

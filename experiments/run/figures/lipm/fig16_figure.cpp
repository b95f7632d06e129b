// Fig. 16: the COM-ZMP trajectory as beta sweeps across 1 (the beta = 1 form between its neighbours).
#include <fstream>

#include <fmt/format.h>

#include "core/planning/trajectory_sampling.hpp"
#include "experiments/run/figures/figure_registry.hpp"
#include "reports/gnuplot.hpp"

namespace pedilab {

namespace {

FigureSection draw_fig16(const FigureCase& c, const FigureContext& context) {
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
    plots += fmt::format("{}'{}' using 't':'{{AXIS}}' with lines lw 1.5 lc palette frac {} title 'beta = {}'",
                         plots.empty() ? "" : ", \\\n     ", name, sweep_fraction(i, c.sweep.size()), c.sweep[i]);
  }
  std::string script = gnuplot_preamble("fig16_beta.png", 1200, 900);
  script += "set key autotitle columnhead\nset palette defined (0 '#1f77b4', 0.5 '#2ca02c', 1 '#d62728')\n"
            "unset colorbox\n";
  script += fmt::format("set multiplot layout 2,2 title '{} / {}: first {} s as beta varies (cf. Fig. 16)'\n",
                        c.scenario, c.planner, kWindow);
  for (const char* quantity : {"com_x", "zmp_x", "com_y", "zmp_y"}) {
    const std::string p = with_axis(plots, quantity);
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

}  // namespace

FigureEntry fig16_figure() { return {"fig16", "beta", "lipm", draw_fig16}; }

}  // namespace pedilab

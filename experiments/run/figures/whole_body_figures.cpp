// The figures of the whole-body check: Fig. 7 (planned against inverse-dynamics ZMP), Fig. 14 and
// Fig. 15 (left-leg torques; the paper's walk and its step-variation walk) and Fig. 10 (the inverse-dynamics ZMP deviation as T sweeps 0.6 ... 0.9).
#include <cmath>
#include <fstream>

#include <fmt/format.h>

#include "core/metrics/margin_profile.hpp"
#include "core/metrics/plan_metrics.hpp"
#include "core/planning/trajectory_sampling.hpp"
#include "core/whole_body/whole_body_pipeline.hpp"
#include "core/whole_body/whole_body_target.hpp"
#include "experiments/run/figures/figure_registry.hpp"
#include "reports/gnuplot.hpp"
#include "reports/report/significant.hpp"
#include "reports/whole_body/whole_body_plots.hpp"

namespace pedilab {

namespace {

struct CheckedCase {
  PlanRun run;
  std::vector<WholeBodyTarget> targets;
  WholeBodyResult result;
};

CheckedCase check_case(const FigureContext& context, const std::string& planner, const Scenario& scenario) {
  CheckedCase c;
  c.run = plan_case(context, planner, scenario);
  sample_plan_targets(c.run.plans, kWholeBodySamplePeriod, c.targets);
  c.result = run_whole_body(context.robot, c.targets, {{}, context.settings.ground_height});
  return c;
}

std::string ik_note(const WholeBodyResult& r) {
  return r.ik_ok() ? std::string() : " The IK did not reach every sample: " + r.metrics.ik_failures.front().message;
}

}  // namespace

FigureSection make_fig7(const FigureCase& c, const FigureContext& context) {
  const auto folder = context.report_folder / "figures" / "fig7";
  std::filesystem::create_directories(folder);
  const CheckedCase checked = check_case(context, c.planner, context.spec->scenario_named(c.scenario));
  plot_zmp_check(folder, checked.targets, checked.result, context.settings.sole, c.scenario + " / " + c.planner);
  const WholeBodyMetrics& m = checked.result.metrics;
  FigureSection s;
  s.title = fmt::format("Fig. 7: planned ZMP against the inverse-dynamics ZMP ({} on {})", c.planner, c.scenario);
  s.body.paragraph(fmt::format(
      "The ZMP of the full multibody motion (IK of the plan, inverse dynamics) against the planned ZMP, with the "
      "support region shaded. Error max {:.1f} mm, RMS {:.1f} mm; least margin {:.1f} mm; {:.4f} s outside the "
      "support region, {:.4f} mm s of violation (the integral of the depth outside).{}",
      1e3 * m.zmp_error_max, 1e3 * m.zmp_error_rms, 1e3 * m.zmp_margin.min, m.zmp_margin.violation_time,
      kMillimetreSecondsPerMetreSecond * m.zmp_margin.violation_integral, ik_note(checked.result)));
  s.body.image("figures/fig7/fig7_zmp_check.png", "planned and inverse-dynamics ZMP (cf. Fig. 7)");
  return s;
}

namespace {

FigureSection leg_torque_figure(const FigureCase& c, const FigureContext& context, const std::string& key,
                                const std::string& paper_figure) {
  const auto folder = context.report_folder / "figures" / key;
  std::filesystem::create_directories(folder);
  const CheckedCase checked = check_case(context, c.planner, context.spec->scenario_named(c.scenario));
  const std::vector<double> seams = interval_start_times(checked.run.plans);
  plot_leg_torques(folder, *context.robot, checked.result, StepFoot::Left, seams, c.scenario + " / " + c.planner, key);
  const WholeBodyMetrics& m = checked.result.metrics;
  FigureSection s;
  s.title = fmt::format("{}: left-leg joint torques ({} on {})", paper_figure, c.planner, c.scenario);
  s.body.paragraph(fmt::format("The whole-body stage's inverse dynamics of the plan, each joint against its own torque "
                               "limit. Largest |tau| / limit {:.2f} at {} (limit {:.3g} N m, its {}); {} joint(s) over "
                               "their limit (dashed red: the limits). Dotted lines: the interval seams (the kicks).{}",
                               m.torque_ratio_max, m.torque_ratio_max_joint, m.torque_ratio_max_limit,
                               m.torque_ratio_max_limit_source, m.joints_over_rating, ik_note(checked.result)));
  std::vector<std::vector<std::string>> rows;
  for (const JointTorquePeak& p : m.torque_peaks) {
    rows.push_back({p.joint, fmt::format("{:.2f}", p.peak), fmt::format("{:.3f}", p.time), fmt::format("{:.3g}", p.limit),
                    p.limit_source, fmt::format("{:.2f}", p.ratio)});
  }
  s.body.table({"joint", "peak |tau| [N m]", "at [s]", "limit [N m]", "limit from", "|tau| / limit"}, rows);
  s.body.image(fmt::format("figures/{0}/{0}_left_leg_torques.png", key), fmt::format("left-leg torques (cf. {})", paper_figure));
  return s;
}

}  // namespace

FigureSection make_fig14(const FigureCase& c, const FigureContext& context) {
  return leg_torque_figure(c, context, "fig14", "Fig. 14");
}

FigureSection make_fig15(const FigureCase& c, const FigureContext& context) {
  return leg_torque_figure(c, context, "fig15", "Fig. 15");
}

FigureSection make_fig10(const FigureCase& c, const FigureContext& context) {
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
    const double hue = c.sweep.size() > 1 ? static_cast<double>(i) / static_cast<double>(c.sweep.size() - 1) : 0.0;
    plots += fmt::format("{}'{}' using 's':'{{AXIS}}' with lines lw 1.2 lc palette frac {} title 'T = {}'",
                         plots.empty() ? "" : ", \\\n     ", name, hue, c.sweep[i]);
  }
  std::string script = gnuplot_preamble("fig10_T.png", 1200, 900);
  script += "set key autotitle columnhead\nset palette defined (0 '#1f77b4', 1 '#d62728')\nunset colorbox\n"
            "set xrange [0:1]\n";
  script += fmt::format("set multiplot layout 2,1 title '{} / {}: inverse-dynamics ZMP minus planned ZMP (cf. Fig. 10)'\n",
                        c.scenario, c.planner);
  for (const char* axis : {"dx", "dy"}) {
    std::string p = plots;
    for (std::size_t at; (at = p.find("{AXIS}")) != std::string::npos;) p.replace(at, 6, axis);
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

}  // namespace pedilab

#include "experiments/run/figures/whole_body/checked_case.hpp"

#include <fmt/format.h>

#include "core/planning/trajectory_sampling.hpp"
#include "reports/whole_body/whole_body_plots.hpp"

namespace pedilab {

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

}  // namespace pedilab

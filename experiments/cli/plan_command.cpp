#include "experiments/cli/plan_command.hpp"

#include <fstream>
#include <ostream>

#include <fmt/format.h>

#include "core/config/yaml_reader.hpp"
#include "core/metrics/plan_metrics.hpp"
#include "core/robot/planner_settings.hpp"
#include "core/robot/robot_model.hpp"
#include "experiments/cli/exit_codes.hpp"
#include "experiments/output/options_json.hpp"
#include "experiments/output/output_folder.hpp"
#include "experiments/output/plan_tables.hpp"
#include "experiments/plan/plan_runner.hpp"
#include "experiments/registry/default_registries.hpp"
#include "experiments/whole_body/whole_body_output.hpp"
#include "reports/gnuplot.hpp"
#include "reports/plan/plan_plots.hpp"

namespace pedilab {

int run_plan_command(const PlanOptions& o, std::ostream& out, std::ostream& err) {
  if (!(o.dt > 0.0)) {
    err << fmt::format("pedilab plan: --dt: must be > 0, got {}\n", o.dt);
    return kExitBadInput;
  }
  Scenario scenario;
  try {
    scenario = load_scenario(o.scenario);
  } catch (const ConfigError& e) {
    err << "pedilab plan: " << e.what() << '\n';
    return kExitBadInput;
  }
  std::shared_ptr<const RobotModel> robot;
  try {
    robot = RobotModel::load(o.robot.empty() ? default_robot_settings_path() : o.robot);
  } catch (const ConfigError& e) {
    err << "pedilab plan: --robot: " << e.what() << '\n';
    return kExitBadInput;
  }
  const PlannerSettings settings = planner_settings_for(*robot);
  ConfiguredPlanner configured;
  try {
    configured = configure_planner(o.planner, settings, default_registries());
  } catch (const ConfigError& e) {
    err << "pedilab plan: " << e.what() << '\n';
    return kExitBadInput;
  }
  const Planner& planner = *configured.planner;
  const std::string& name = o.planner.name;
  auto workspace = planner.make_workspace();
  PlanRun run;
  try {
    run = run_plan(name, planner, *workspace, scenario);
  } catch (const InvalidCommand& e) {
    err << fmt::format("pedilab plan: {}: {}\n", o.scenario.string(), e.what());
    return kExitBadInput;
  } catch (const NumericalError& e) {
    err << "pedilab plan: " << e.what() << '\n';
    return kExitFailure;
  }
  std::vector<TimedSample> samples;
  sample_plans(run.plans, o.dt, settings.sole, samples);
  const PlanMetrics metrics = compute_plan_metrics(run.plans, settings.sole);
  try {
    StagedOutputFolder folder(o.out);
    write_trajectory_csv(folder.path() / "trajectory.csv", samples);
    write_intervals_csv(folder.path() / "intervals.csv", run);
    nlohmann::json json = plan_metrics_json(metrics, run);
    json["scenario"] = scenario.name;
    json["planner"] = name;
    json["planner_options"] = options_json(configured.entry->options, configured.options);
    json["dt"] = o.dt;
    const std::string title = scenario.name + " / " + name;
    if (o.whole_body) {
      const WholeBodyCheck check = run_whole_body_check(folder.path(), robot, run.plans, o.plots, title,
                                                        {{}, settings.ground_height});
      json["whole_body"] = check.metrics;
      if (!check.result.ik_ok()) {
        // The plan cannot be realised by this robot: a failure, with where and why.
        err << "pedilab plan: --whole-body: " << check.result.metrics.ik_failures.front().message << '\n';
        return kExitFailure;
      }
    }
    write_file_atomically(folder.path() / "metrics.json", json.dump(2) + "\n");
    if (o.plots) plot_plan_figures(folder.path(), run.plans, settings.sole, title);
    folder.commit();
  } catch (const std::exception& e) {  // I/O and plotting failures
    err << "pedilab plan: " << e.what() << '\n';
    return kExitFailure;
  }
  out << fmt::format("planned {} intervals ({:.3f} s) of {} with {} into {}\n", run.plans.size(),
                     metrics.duration, scenario.name, name, o.out.string());
  out << fmt::format("  COM goal gap max: x {:.1f} mm, y {:.1f} mm; ZMP end gap max (L/R steps): x {:.1f} mm, y {:.1f} mm; least LIPM ZMP margin {:.1f} mm\n",
                     1e3 * metrics.axes[0].com_goal_gap_max, 1e3 * metrics.axes[1].com_goal_gap_max,
                     1e3 * metrics.axes[0].zmp_end_gap_max.step, 1e3 * metrics.axes[1].zmp_end_gap_max.step,
                     1e3 * metrics.zmp_margin_min);
  if (!metrics.unsolved_intervals.empty()) {
    err << fmt::format("pedilab plan: warning: the solver did not converge in intervals {}\n",
                       fmt::join(metrics.unsolved_intervals, ", "));
  }
  return kExitOk;
}

}  // namespace pedilab

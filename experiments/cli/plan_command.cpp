#include "experiments/cli/plan_command.hpp"

#include <fstream>
#include <ostream>

#include <fmt/format.h>

#include "core/config/yaml_reader.hpp"
#include "experiments/cli/exit_codes.hpp"
#include "experiments/cli/plan_whole_body.hpp"
#include "experiments/output/output_folder.hpp"
#include "experiments/output/plan_tables.hpp"
#include "experiments/plan/plan_outputs.hpp"
#include "experiments/robot/robot_layer.hpp"
#include "reports/gnuplot.hpp"
#include "reports/plan/plan_plots.hpp"

namespace pedilab {

// Exceptions escape to run_guarded (exit_status.hpp): refused input (ConfigError, an --out that
// cannot be a folder) exits 2, a failed run (NumericalError, I/O, plotting) 1.
int run_plan_command(const PlanOptions& o, std::ostream& out, std::ostream& err) {
  if (!(o.dt > 0.0)) {
    err << fmt::format("pedilab plan: --dt: must be > 0, got {}\n", o.dt);
    return kExitBadInput;
  }
  if (o.whole_body) require_robot_layer("--whole-body");
  if (o.render.any()) require_robot_layer(o.render.strip.empty() ? "--render-video" : "--render-strip");
  check_render_options(o.render);
  if (!o.render.strip.empty() && !o.whole_body) {
    throw ConfigError("--render-strip: needs --whole-body (the strip shows the whole-body check's postures)");
  }
  if (!o.render.video.empty()) throw ConfigError("--render-video: only `pedilab drive` renders videos");
  check_output_folder(o.out);  // before any work
  const ScenarioPlan planned = plan_scenario_file(o.scenario, o.robot, o.planner, o.package_path);
  for (const std::string& note : planned.robot_notes) err << "pedilab plan: note: " << note << "\n";
  const Scenario& scenario = planned.scenario;
  const PlannerSettings& settings = planned.settings;
  const PlanRun& run = planned.run;
  const std::string& name = o.planner.name;
  const std::string title = scenario.name + " / " + name;
  const PlanOutputs outputs = plan_outputs(planned, name, o.dt);
  const PlanMetrics& metrics = outputs.metrics;
  // An unsolved plan is written (metrics.json says all_solved: false, intervals.csv why) but never
  // checked as if it were valid, and the command fails.
  const bool solved = metrics.unsolved_intervals.empty();
  const WholeBodyPlanStep whole_body =
      o.whole_body && solved ? prepare_whole_body_plan(planned, o, title, out, err) : nullptr;
  {
    StagedOutputFolder folder(o.out);
    write_trajectory_csv(folder.path() / "trajectory.csv", outputs.samples);
    write_intervals_csv(folder.path() / "intervals.csv", run);
    nlohmann::json json = outputs.document;
    // The plan cannot be realised by this robot: a failure, with where and why.
    if (whole_body && !whole_body(folder.path(), json)) return kExitFailure;
    write_file_atomically(folder.path() / "metrics.json", json.dump(2) + "\n");
    if (o.plots) plot_plan_figures(folder.path(), run.plans, settings.sole, title);
    folder.commit();
  }
  out << fmt::format("planned {} intervals ({:.3f} s) of {} with {} into {}\n", run.plans.size(),
                     metrics.duration, scenario.name, name, o.out.string());
  out << fmt::format("  COM goal gap max: x {:.1f} mm, y {:.1f} mm; ZMP end gap max (L/R steps): x {:.1f} mm, y {:.1f} mm; least LIPM ZMP margin {:.1f} mm\n",
                     1e3 * metrics.axes[0].com_goal_gap_max, 1e3 * metrics.axes[1].com_goal_gap_max,
                     1e3 * metrics.axes[0].zmp_end_gap_max.step, 1e3 * metrics.axes[1].zmp_end_gap_max.step,
                     1e3 * metrics.zmp_margin.min);
  if (!solved) {
    const int first = metrics.unsolved_intervals.front();
    err << fmt::format("pedilab plan: unsolved: steps[{}] ({}); unsolved intervals {}{}\n", first,
                       describe_outcome(run.plans[static_cast<std::size_t>(first)].diagnostics),
                       fmt::join(metrics.unsolved_intervals, ", "), o.whole_body ? "; no whole-body check" : "");
    return kExitFailure;
  }
  return kExitOk;
}

}  // namespace pedilab

#include "experiments/run/figures/lipm/planned_motion.hpp"

#include "core/planning/trajectory_sampling.hpp"
#include "experiments/output/plan_tables.hpp"

namespace pedilab {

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

}  // namespace pedilab

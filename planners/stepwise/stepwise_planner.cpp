#include "planners/stepwise/stepwise_planner.hpp"

#include <fmt/format.h>

namespace pedilab {

StepwiseRelaxedPlanner::StepwiseRelaxedPlanner(std::unique_ptr<const IntervalSolver> solver,
                                               const PlannerSettings& settings, const StepwiseOptions& options)
    : PlannerWith(settings), solver_(std::move(solver)), options_(options) {}

std::unique_ptr<StepwiseWorkspace> StepwiseRelaxedPlanner::create_workspace() const {
  auto ws = std::make_unique<StepwiseWorkspace>();
  ws->solver = solver_->make_workspace();
  return ws;
}

void StepwiseRelaxedPlanner::plan_axes(const PlanRequest& request, StepwiseWorkspace& workspace,
                                       IntervalPlan& out) const {
  for (int a = 0; a < 2; ++a) {
    AxisPlan& axis = out.axes[static_cast<std::size_t>(a)];
    // A variant's fixed weights and beta replace the command's (the problem records what was used).
    axis.problem.weights = options_.weights_for(a, axis.problem.weights);
    hold_zmp_start(request, axis.problem.weights);
    axis.problem.beta = options_.beta_for(axis.problem.beta);
    IntervalSolution solution;
    solver_->solve(axis.problem, *workspace.solver, solution);
    axis.trajectory.set_exponential(axis.problem, solution);
    axis.planned = solution.boundary;
    out.diagnostics.merge(solution.diagnostics);
  }
}

void register_stepwise_planners(Registries& registries) {
  // Each stepwise planner has its solver's traits, and the stepwise options (the solvers have none).
  const OptionsSchema<StepwiseOptions> schema = stepwise_options_schema();
  for (const auto& entry : registries.solvers.entries()) {
    registries.planners.add(
        {entry.name,
         fmt::format("stepwise planner of the paper (Sec. III) on the {} interval solver", entry.name), entry.traits,
         schema.descriptors(),
         [make_solver = entry.factory, schema](const PlannerSettings& settings,
                                               const OptionValues& options) -> std::unique_ptr<const Planner> {
           return std::make_unique<StepwiseRelaxedPlanner>(make_solver(settings.solver, OptionValues{}), settings,
                                                           schema.build(options));
         }});
  }
  for (const auto& [name, reason] : registries.solvers.unavailable()) registries.planners.add_unavailable(name, reason);
}

}  // namespace pedilab

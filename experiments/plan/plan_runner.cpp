#include "experiments/plan/plan_runner.hpp"

#include <span>

#include <fmt/format.h>

namespace pedilab {

PlanRun run_plan(const std::string& planner_name, const Planner& planner, PlannerWorkspace& workspace,
                 const Scenario& scenario) {
  PlanRun run;
  run.planner = planner_name;
  run.plans.resize(scenario.steps.size());
  run.plan_seconds.resize(scenario.steps.size());
  const std::span<const StepCommand> commands(scenario.steps);
  PlannerState state = scenario.initial;
  for (std::size_t k = 0; k < commands.size(); ++k) {
    const auto start = std::chrono::steady_clock::now();
    try {
      planner.plan({state, commands.subspan(k)}, workspace, run.plans[k]);
    } catch (const InvalidCommand& e) {
      throw InvalidCommand(fmt::format("steps[{}].{}", k, e.key()), e.what());
    } catch (const NumericalError& e) {
      throw NumericalError(fmt::format("{} at steps[{}]: {}", planner_name, k, e.what()));
    }
    run.plan_seconds[k] = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    state = run.plans[k].end_state();
  }
  return run;
}

}  // namespace pedilab

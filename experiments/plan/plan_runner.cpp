#include "experiments/plan/plan_runner.hpp"

#include <span>

#include <fmt/format.h>

#include "core/metrics/lock_wait.hpp"

namespace pedilab {

std::vector<int> PlanRun::unsolved() const {
  std::vector<int> out;
  for (std::size_t k = 0; k < plans.size(); ++k) {
    if (plans[k].diagnostics.status != SolveStatus::Solved) out.push_back(static_cast<int>(k));
  }
  return out;
}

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
    const double waited_before = lock_wait_seconds();
    try {
      planner.plan({state, commands.subspan(k)}, workspace, run.plans[k]);
    } catch (const InvalidCommand& e) {
      throw InvalidCommand(fmt::format("steps[{}].{}", k, e.key()), e.what());
    } catch (const NumericalError& e) {
      throw NumericalError(fmt::format("{} at steps[{}]: {}", planner_name, k, e.what()));
    }
    // Without the time spent waiting for another thread's Ipopt solve (the MUMPS lock).
    run.plan_seconds[k] = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count() -
                          (lock_wait_seconds() - waited_before);
    state = run.plans[k].end_state();
  }
  return run;
}

}  // namespace pedilab

#include "experiments/plan/plan_runner.hpp"

#include <fmt/format.h>

#include "core/planning/plan_sequence.hpp"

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
  try {
    plan_sequence(planner, workspace, scenario.initial, scenario.steps, run.plans, &run.plan_seconds);
  } catch (const NumericalError& e) {
    throw NumericalError(fmt::format("{} {}", planner_name, e.what()));
  }
  return run;
}

}  // namespace pedilab

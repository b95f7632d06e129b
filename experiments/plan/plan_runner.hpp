#pragma once
// A scenario planned by a named planner (plan_sequence, timed per interval): what the front ends,
// stages and figures keep of a plan.

#include <chrono>
#include <string>
#include <vector>

#include "core/planning/interval_plan.hpp"
#include "core/planning/planner.hpp"
#include "experiments/scenario/scenario.hpp"

namespace pedilab {

struct PlanRun {
  std::string planner;
  std::vector<IntervalPlan> plans;
  std::vector<double> plan_seconds;  // wall time of each interval's plan() call

  // The intervals whose solver did not report Solved: such a plan is never driven or checked as
  // if it were valid.
  std::vector<int> unsolved() const;
};

// Throws InvalidCommand (keyed steps[k].<key>) or NumericalError (naming the planner and the step).
PlanRun run_plan(const std::string& planner_name, const Planner& planner, PlannerWorkspace& workspace,
                 const Scenario& scenario);

}  // namespace pedilab

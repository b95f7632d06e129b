#pragma once
// Plans a whole command sequence interval by interval (the paper's continual planning): each
// interval starts from the state the previous one reached, with a fresh time origin. The one loop
// every front end, stage and test plans a scenario with (experiments' run_plan adds its name).

#include <span>
#include <vector>

#include "core/planning/interval_plan.hpp"
#include "core/planning/planner.hpp"

namespace pedilab {

// Resizes `plans` to commands.size() and fills it. Existing elements are reused, so a repeated
// call with the same number of commands does not allocate for planners with fixed piece counts.
// With `plan_seconds`, also each interval's plan() wall time, less any time spent waiting for
// another thread's Ipopt solve (the MUMPS lock, core/metrics/lock_wait.hpp). Throws InvalidCommand
// keyed "steps[k].<key>", NumericalError naming steps[k].
void plan_sequence(const Planner& planner, PlannerWorkspace& workspace, const PlannerState& initial,
                   std::span<const StepCommand> commands, std::vector<IntervalPlan>& plans,
                   std::vector<double>* plan_seconds = nullptr);

}  // namespace pedilab

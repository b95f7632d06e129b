#pragma once
// Plans a whole command sequence interval by interval (the paper's continual planning): each
// interval starts from the state the previous one reached, with a fresh time origin.

#include <span>
#include <vector>

#include "core/planning/interval_plan.hpp"
#include "core/planning/planner.hpp"

namespace pedilab {

// Resizes `plans` to commands.size() and fills it. Existing elements are reused, so a repeated
// call with the same number of commands does not allocate for planners with fixed piece counts.
void plan_sequence(const Planner& planner, PlannerWorkspace& workspace, const PlannerState& initial,
                   std::span<const StepCommand> commands, std::vector<IntervalPlan>& plans);

}  // namespace pedilab

#include "core/planning/plan_sequence.hpp"

namespace pedilab {

void plan_sequence(const Planner& planner, PlannerWorkspace& workspace, const PlannerState& initial,
                   std::span<const StepCommand> commands, std::vector<IntervalPlan>& plans) {
  plans.resize(commands.size());
  PlannerState state = initial;
  for (std::size_t k = 0; k < commands.size(); ++k) {
    planner.plan({state, commands.subspan(k)}, workspace, plans[k]);
    state = plans[k].end_state();
  }
}

}  // namespace pedilab

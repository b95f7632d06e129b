#include "core/planning/plan_sequence.hpp"

#include <chrono>

#include <fmt/format.h>

#include "core/metrics/lock_wait.hpp"

namespace pedilab {

void plan_sequence(const Planner& planner, PlannerWorkspace& workspace, const PlannerState& initial,
                   std::span<const StepCommand> commands, std::vector<IntervalPlan>& plans,
                   std::vector<double>* plan_seconds) {
  plans.resize(commands.size());
  if (plan_seconds) plan_seconds->resize(commands.size());
  PlannerState state = initial;
  for (std::size_t k = 0; k < commands.size(); ++k) {
    const auto start = std::chrono::steady_clock::now();
    const double waited_before = lock_wait_seconds();
    try {
      planner.plan({state, commands.subspan(k)}, workspace, plans[k]);
    } catch (const InvalidCommand& e) {
      throw InvalidCommand(fmt::format("steps[{}].{}", k, e.key()), e.what());
    } catch (const NumericalError& e) {
      throw NumericalError(fmt::format("at steps[{}]: {}", k, e.what()));
    }
    if (plan_seconds) {
      (*plan_seconds)[k] = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count() -
                           (lock_wait_seconds() - waited_before);
    }
    state = plans[k].end_state();
  }
}

}  // namespace pedilab

#pragma once
// The paper's semiautomatic continual planner (Sec. III) over any interval solver: each axis of
// the next interval is the relaxed problem of eq. (23)-(26), solved by the configured interval
// solver and turned into the exponential-ZMP trajectory (10)-(12). With the bcr solver this is the
// paper's planner; with a cross-check solver it must give the same motion.

#include <memory>

#include "core/planning/interval_solver.hpp"
#include "core/planning/planner.hpp"
#include "core/planning/registry.hpp"
#include "planners/stepwise/stepwise_options.hpp"

namespace pedilab {

struct StepwiseWorkspace : PlannerWorkspace {
  std::unique_ptr<IntervalSolverWorkspace> solver;
};

class StepwiseRelaxedPlanner final : public PlannerWith<StepwiseWorkspace> {
 public:
  StepwiseRelaxedPlanner(std::unique_ptr<const IntervalSolver> solver, const PlannerSettings& settings,
                         const StepwiseOptions& options = {});

 protected:
  std::unique_ptr<StepwiseWorkspace> create_workspace() const override;
  void plan_axes(const PlanRequest& request, StepwiseWorkspace& workspace,
                 IntervalPlan& out) const override;

 private:
  std::unique_ptr<const IntervalSolver> solver_;
  StepwiseOptions options_;
};

// Registers, for every interval solver already in `registries`, a stepwise planner of the same
// name, so `pedilab plan --planner X` runs the paper's planner on solver X.
void register_stepwise_planners(Registries& registries);

}  // namespace pedilab

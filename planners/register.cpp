#include "planners/register.hpp"

#include "planners/adaptive/adaptive_planner.hpp"
#include "planners/bcr/bcr_solver.hpp"

namespace pedilab {

void register_paper_solvers(Registries& registries) {
  PlannerTraits traits;
  traits.family = "paper";
  traits.reference = "Sugihara & Nakamura 2009, the closed-form relaxed solution (21)-(22)";
  traits.allocation_free_when_warm = true;
  registries.solvers.add({"bcr", "the paper's closed-form relaxed solution (21)-(22), no iteration", traits, {},
                          [](const SolverSettings&, const OptionValues&) -> std::unique_ptr<const IntervalSolver> {
                            return std::make_unique<BcrSolver>();
                          }});
}

void register_paper_planners(Registries& registries) {
  PlannerTraits adaptive;
  adaptive.family = "adaptive";
  adaptive.reference = "Sugihara & Nakamura 2009's relaxed solution with weights chosen per interval (pedilab)";
  adaptive.allocation_free_when_warm = true;
  adaptive.iterations = "candidate weight pairs whose support margin was predicted";
  registries.planners.add({"bcr-adaptive",
                           "stepwise bcr, q1..q4 per interval from a log family around the command's, by goal cost "
                           "and predicted support margin",
                           adaptive, adaptive_options_schema().descriptors(),
                           typed_factory<AdaptiveWeightsPlanner>(adaptive_options_schema())});
}

}  // namespace pedilab

#include "planners/register.hpp"

#include "planners/bcr/bcr_solver.hpp"

namespace pedilab {

void register_paper_solvers(Registries& registries) {
  PlannerTraits traits;
  traits.family = PlannerFamily::Paper;
  traits.reference = "Sugihara & Nakamura 2009, the closed-form relaxed solution (21)-(22)";
  traits.allocation_free_when_warm = true;
  registries.solvers.add({"bcr", "the paper's closed-form relaxed solution (21)-(22), no iteration", traits, {},
                          [](const SolverSettings&, const OptionValues&) -> std::unique_ptr<const IntervalSolver> {
                            return std::make_unique<BcrSolver>();
                          }});
}

}  // namespace pedilab

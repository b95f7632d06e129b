#include "planners/register.hpp"

#include "planners/bcr/bcr_solver.hpp"

namespace pedilab {

void register_paper_solvers(Registries& registries) {
  registries.solvers.add("bcr", "the paper's closed-form relaxed solution (21)-(22), no iteration",
                         [](const SolverSettings&) -> std::unique_ptr<const IntervalSolver> {
                           return std::make_unique<BcrSolver>();
                         });
}

}  // namespace pedilab

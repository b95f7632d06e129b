#pragma once
#include "core/planning/registry.hpp"

namespace pedilab {

// Adds the paper's interval solver (bcr) to the registries.
void register_paper_solvers(Registries& registries);

// Adds the planners built on the paper's solver with a formulation of their own (bcr-adaptive).
void register_paper_planners(Registries& registries);

}  // namespace pedilab

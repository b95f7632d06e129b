#pragma once
#include "core/planning/registry.hpp"

namespace pedilab {

// Adds the paper's interval solver (bcr) to the registries.
void register_paper_solvers(Registries& registries);

}  // namespace pedilab

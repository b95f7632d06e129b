#pragma once
// Entry points that add the baselines to the registries (names and factories in register.cpp).
#include "core/planning/registry.hpp"

namespace pedilab {

// Adds the cross-check interval solvers of baselines/ to the registries.
void register_baseline_solvers(Registries& registries);

// Adds the planners with their own formulations (called after the stepwise planners exist).
void register_baseline_planners(Registries& registries);

}  // namespace pedilab

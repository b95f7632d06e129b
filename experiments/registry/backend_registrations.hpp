#pragma once
// Every optional backend's registration (Ipopt, NLopt, Ceres: baselines/CMakeLists.txt's
// pedilab_baseline_backend list), solvers and planners apart, as the assembly orders them: a
// backend's solvers before the stepwise planners are made from them, its planners after.
#include "core/planning/registry.hpp"

namespace pedilab {

void register_backend_solvers(Registries& registries);
void register_backend_planners(Registries& registries);

}  // namespace pedilab

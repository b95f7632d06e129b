#pragma once
// The one place where the libraries' registration functions are called: every interval solver,
// then a stepwise planner per interval solver, then the planners with their own formulations.

#include "core/planning/registry.hpp"

namespace pedilab {

const Registries& default_registries();

}  // namespace pedilab

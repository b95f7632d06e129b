#include "baselines/register.hpp"

namespace pedilab {

void register_baseline_solvers(Registries&) {}

void register_baseline_planners(Registries&) {}

}  // namespace pedilab

#pragma once
// The built-in stabilisers, registered by name with their traits and options.

#include "core/planning/registry.hpp"

namespace pedilab {

void register_stabilisers(Registries& registries);

}  // namespace pedilab

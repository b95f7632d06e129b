#pragma once
// The built-in stepping layers, registered by name with their traits and options.

#include "core/planning/registry.hpp"

namespace pedilab {

void register_stepping_layers(Registries& registries);

}  // namespace pedilab

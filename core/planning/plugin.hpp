#pragma once
// Planners, stabilisers and stepping layers from a shared library ("plugins"), loaded by `pedilab
// list|plan|drive|run --plugin PATH` or an experiment file's `plugins:` list. A plugin is built
// against an installed pedilab (find_package(pedilab), target pedilab::planning) and defines its
// registration once:
//
//   #include <pedilab/core/planning/plugin.hpp>
//   PEDILAB_PLUGIN(registries) {
//     registries.planners.add({"my-planner", "one line", traits, options, factory});
//     registries.stabilisers.add({"my-stabiliser", "one line", stabiliser_traits, options, factory});
//     registries.stepping.add({"my-stepping", "one line", stepping_traits, options, factory});
//   }
//
// Its planners then run through every stage, the conformance checks and the report like the
// built-in ones, its stabilisers wherever a robot is driven (core/stabiliser/stabiliser.hpp), its stepping layers
// wherever a robot is driven online (core/stepping/stepping_layer.hpp).
// Interval solvers cannot be added. The loader compares the pedilab version the plugin was built against with its
// own and refuses a plugin of another version (the Registries' layout may differ).
#include "core/planning/pedilab_version.hpp"
#include "core/planning/registry.hpp"

// The two C symbols the loader looks up (experiments/registry/default_registries.cpp).
#define PEDILAB_PLUGIN_VERSION_SYMBOL "pedilab_plugin_version"
#define PEDILAB_PLUGIN_REGISTER_SYMBOL "pedilab_plugin_register"

#define PEDILAB_PLUGIN(registries)                                                                       \
  static void pedilab_plugin_registration(::pedilab::Registries& registries);                            \
  extern "C" __attribute__((visibility("default"))) const char* pedilab_plugin_version() {                \
    return PEDILAB_VERSION_STRING;                                                                        \
  }                                                                                                       \
  extern "C" __attribute__((visibility("default"))) void pedilab_plugin_register(::pedilab::Registries& r) { \
    pedilab_plugin_registration(r);                                                                      \
  }                                                                                                       \
  static void pedilab_plugin_registration(::pedilab::Registries& registries)

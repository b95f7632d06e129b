// A plugin built against another pedilab version: the loader must refuse it before registering.
#include "core/planning/plugin.hpp"

extern "C" __attribute__((visibility("default"))) const char* pedilab_plugin_version() { return "0.0.0-other"; }
extern "C" __attribute__((visibility("default"))) void pedilab_plugin_register(pedilab::Registries&) {}

#pragma once
// The one place where the libraries' registration functions are called: every interval solver,
// then a stepwise planner per interval solver, then the planners with their own formulations, then
// those of the plugins loaded.

#include <filesystem>
#include <string>
#include <vector>

#include "core/planning/registry.hpp"

namespace pedilab {

const Registries& default_registries();

// Loads a plugin (core/planning/plugin.hpp) and adds its planners to default_registries(). Call
// before any thread uses the registries. Throws ConfigError naming the file when it cannot be
// loaded, lacks the entry points, was built against another pedilab version, or registers a name
// twice. A plugin stays loaded until the process ends (its factories live in the registries);
// loading the same file again does nothing. Returns the names of the planners it added.
std::vector<std::string> load_plugin(const std::filesystem::path& path);

// The plugins loaded so far (canonical paths): inputs of a run's results, like its files.
const std::vector<std::filesystem::path>& loaded_plugins();

}  // namespace pedilab

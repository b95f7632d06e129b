#pragma once
// The one place where the libraries' registration functions are called: every interval solver,
// then a stepwise planner per interval solver, then the planners with their own formulations, the
// stabilisers, then those of the plugins loaded.

#include <filesystem>
#include <functional>
#include <string>
#include <vector>

#include "core/planning/registry.hpp"

namespace pedilab {

const Registries& default_registries();

// Loads a plugin (core/planning/plugin.hpp) and adds its planners and stabilisers to
// default_registries(). Call before any thread uses the registries. Throws ConfigError naming the
// file when it cannot be loaded, lacks the entry points, was built against another pedilab
// version, or registers a name twice. A plugin stays loaded until the process ends (its factories
// live in the registries); loading the same file again does nothing. Returns the names it added
// (its planners, then its stabilisers, then its stepping layers).
std::vector<std::string> load_plugin(const std::filesystem::path& path);

// Adds planners and stabilisers to default_registries() at run time (what a plugin's entry point
// and the Python module's register_planner do): `add` registers into a copy, which replaces the
// registries only if it succeeded and added no interval solver, so a failure leaves them as they
// were. Call when no other thread uses the registries. Throws std::invalid_argument (a name
// registered twice, a solver added) with `origin: ` before the reason. Returns the names added
// (planners, then stabilisers, then stepping layers).
std::vector<std::string> add_registrations(const std::string& origin, const std::function<void(Registries&)>& add);

// The plugins loaded so far (canonical paths): inputs of a run's results, like its files.
const std::vector<std::filesystem::path>& loaded_plugins();

}  // namespace pedilab

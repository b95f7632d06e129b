#include "experiments/registry/default_registries.hpp"

#include <dlfcn.h>

#include <fmt/format.h>

#include "baselines/register.hpp"
#include "core/config/yaml_reader.hpp"
#include "core/planning/plugin.hpp"
#include "core/stabiliser/register_stabilisers.hpp"
#include "core/stepping/register_stepping.hpp"
#include "experiments/registry/backend_registrations.hpp"
#include "planners/register.hpp"
#include "planners/stepwise/stepwise_planner.hpp"

namespace pedilab {

namespace {

Registries build() {
  Registries r;
  register_paper_solvers(r);
  register_baseline_solvers(r);
  register_backend_solvers(r);
  register_stepwise_planners(r);
  register_paper_planners(r);
  register_baseline_planners(r);
  register_backend_planners(r);
  register_stabilisers(r);
  register_stepping_layers(r);
  return r;
}

Registries& registries() {
  static Registries r = build();
  return r;
}

std::vector<std::filesystem::path>& plugin_files() {
  static std::vector<std::filesystem::path> loaded;
  return loaded;
}

}  // namespace

const Registries& default_registries() { return registries(); }

const std::vector<std::filesystem::path>& loaded_plugins() { return plugin_files(); }

std::vector<std::string> add_registrations(const std::string& origin, const std::function<void(Registries&)>& add) {
  // Registered into a copy first: a registration that fails half-way leaves the registries as they were.
  Registries& live = registries();
  Registries candidate = live;
  const std::size_t planners = candidate.planners.entries().size();
  const std::size_t stabilisers = candidate.stabilisers.entries().size();
  const std::size_t stepping = candidate.stepping.entries().size();
  try {
    add(candidate);
  } catch (const std::exception& e) {
    throw std::invalid_argument(fmt::format("{}: its registration failed: {}", origin, e.what()));
  }
  if (candidate.solvers.entries().size() != live.solvers.entries().size()) {
    throw std::invalid_argument(
        fmt::format("{}: registers interval solvers; only planners, stabilisers and stepping layers can be added", origin));
  }
  std::vector<std::string> added;
  for (std::size_t i = planners; i < candidate.planners.entries().size(); ++i) {
    added.push_back(candidate.planners.entries()[i].name);
  }
  for (std::size_t i = stabilisers; i < candidate.stabilisers.entries().size(); ++i) {
    added.push_back(candidate.stabilisers.entries()[i].name);
  }
  for (std::size_t i = stepping; i < candidate.stepping.entries().size(); ++i) {
    added.push_back(candidate.stepping.entries()[i].name);
  }
  live = std::move(candidate);
  return added;
}

std::vector<std::string> load_plugin(const std::filesystem::path& path) {
  const std::string file = path.string();
  std::error_code ec;
  const std::filesystem::path canonical = std::filesystem::canonical(path, ec);
  if (ec) throw ConfigError(fmt::format("{}: plugin: no such file", file));
  for (const auto& loaded : plugin_files()) {
    if (loaded == canonical) return {};
  }
  void* handle = dlopen(canonical.c_str(), RTLD_NOW | RTLD_LOCAL);
  if (!handle) throw ConfigError(fmt::format("{}: plugin: cannot load: {}", file, dlerror()));
  using VersionFn = const char* (*)();
  using RegisterFn = void (*)(Registries&);
  const auto version = reinterpret_cast<VersionFn>(dlsym(handle, PEDILAB_PLUGIN_VERSION_SYMBOL));
  const auto add = reinterpret_cast<RegisterFn>(dlsym(handle, PEDILAB_PLUGIN_REGISTER_SYMBOL));
  if (!version || !add) {
    dlclose(handle);
    throw ConfigError(fmt::format("{}: plugin: not a pedilab plugin (no {} / {}: define it with PEDILAB_PLUGIN, "
                                  "core/planning/plugin.hpp)",
                                  file, PEDILAB_PLUGIN_VERSION_SYMBOL, PEDILAB_PLUGIN_REGISTER_SYMBOL));
  }
  const std::string built_against = version();
  if (built_against != PEDILAB_VERSION_STRING) {
    dlclose(handle);
    throw ConfigError(fmt::format("{}: plugin: built against pedilab {}, this is pedilab {}: rebuild it", file,
                                  built_against, PEDILAB_VERSION_STRING));
  }
  std::vector<std::string> added;
  try {
    added = add_registrations(file + ": plugin", add);
  } catch (const std::invalid_argument& e) {
    throw ConfigError(e.what());
  }
  plugin_files().push_back(canonical);  // never closed: the registries hold its factories
  return added;
}

}  // namespace pedilab

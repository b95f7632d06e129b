#include "experiments/registry/stepping_options.hpp"

#include <fmt/format.h>

#include "core/config/option_reader.hpp"
#include "core/config/yaml_reader.hpp"
#include "core/stepping/stepping_settings_for.hpp"

namespace pedilab {

ResolvedStepping resolve_stepping(const SteppingChoice& choice, const Registries& registries) {
  ResolvedStepping out;
  const std::string name = choice.name.empty() ? "none" : choice.name;
  out.entry = registries.stepping.find(name);
  if (!out.entry) {
    throw ConfigError(fmt::format("--stepping: unknown stepping layer '{}' (known: {})", name,
                                  fmt::join(registries.stepping.names(), ", ")));
  }
  OptionValues overrides;
  for (const std::string& assignment : choice.assignments) {
    try {
      apply_option_assignment(assignment, out.entry->options, overrides);
    } catch (const OptionError& e) {
      throw ConfigError(fmt::format("--stepping-option: {}", e.what()));
    }
  }
  for (const auto& [key, value] : choice.values.entries()) overrides.set(key, value);
  try {
    out.options = out.entry->options.resolve(overrides);
  } catch (const OptionError& e) {
    throw ConfigError(fmt::format("stepping options: {}", e.what()));
  }
  return out;
}

std::unique_ptr<const SteppingLayer> make_stepping(const ResolvedStepping& resolved, const PlannerSettings& planner) {
  try {
    return resolved.entry->factory(stepping_settings_for(planner), resolved.options);
  } catch (const std::invalid_argument& e) {
    throw ConfigError(fmt::format("--stepping {}: {}", resolved.entry->name, e.what()));
  }
}

bool stepping_applies(const PlannerTraits& planner) { return !planner.chooses_footsteps; }

}  // namespace pedilab

#include "experiments/registry/stepping_options.hpp"

#include <fmt/format.h>

#include "core/config/option_reader.hpp"
#include "core/config/yaml_reader.hpp"
#include "core/stepping/stepping_settings_for.hpp"
#include "experiments/registry/choice_options.hpp"

namespace pedilab {

ResolvedStepping resolve_stepping(const SteppingChoice& choice, const Registries& registries) {
  ResolvedStepping out;
  const std::string name = choice.name.empty() ? "none" : choice.name;
  out.entry = registries.stepping.find(name);
  if (!out.entry) {
    throw ConfigError(fmt::format("--stepping: unknown stepping layer '{}' (known: {})", name,
                                  fmt::join(registries.stepping.names(), ", ")));
  }
  out.options = resolve_choice_options(out.entry->options, {}, choice.assignments, choice.values, "stepping");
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

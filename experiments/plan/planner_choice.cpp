#include "experiments/plan/planner_choice.hpp"

#include <fmt/format.h>

#include "core/config/option_reader.hpp"
#include "core/config/yaml_reader.hpp"

namespace pedilab {

ConfiguredPlanner configure_planner(const PlannerChoice& choice, const PlannerSettings& settings,
                                    const Registries& registries) {
  ConfiguredPlanner out;
  out.entry = registries.planners.find(choice.name);
  if (!out.entry) {
    throw ConfigError(fmt::format("--planner: unknown planner '{}' (known: {})", choice.name,
                                  fmt::join(registries.planners.names(), ", ")));
  }
  OptionValues overrides;
  if (!choice.options_file.empty()) overrides = read_options_file(choice.options_file, out.entry->options);
  for (const std::string& assignment : choice.assignments) {
    try {
      apply_option_assignment(assignment, out.entry->options, overrides);
    } catch (const OptionError& e) {
      throw ConfigError(fmt::format("--option: {}", e.what()));
    }
  }
  for (const auto& [key, value] : choice.values.entries()) overrides.set(key, value);
  try {
    out.options = out.entry->options.resolve(overrides);
  } catch (const OptionError& e) {  // only `values` can still be refused: the rest was checked
    throw ConfigError(fmt::format("options: {}", e.what()));
  }
  try {
    out.planner = out.entry->factory(settings, out.options);
  } catch (const std::invalid_argument& e) {  // a combination of options the planner refuses
    throw ConfigError(fmt::format("--planner {}: {}", choice.name, e.what()));
  }
  return out;
}

}  // namespace pedilab

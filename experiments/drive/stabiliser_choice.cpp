#include "experiments/drive/stabiliser_choice.hpp"

#include <fmt/format.h>

#include "core/config/option_reader.hpp"
#include "core/config/yaml_reader.hpp"
#include "core/driver/stabiliser_settings_for.hpp"

namespace pedilab {

ConfiguredStabiliser configure_stabiliser(const StabiliserChoice& choice, const MujocoRobot& robot,
                                          const Registries& registries) {
  ConfiguredStabiliser out;
  out.entry = registries.stabilisers.find(choice.name);
  if (!out.entry) {
    throw ConfigError(fmt::format("--stabiliser: unknown stabiliser '{}' (known: {})", choice.name,
                                  fmt::join(registries.stabilisers.names(), ", ")));
  }
  OptionValues overrides;
  for (const std::string& assignment : choice.assignments) {
    try {
      apply_option_assignment(assignment, out.entry->options, overrides);
    } catch (const OptionError& e) {
      throw ConfigError(fmt::format("--stabiliser-option: {}", e.what()));
    }
  }
  for (const auto& [key, value] : choice.values.entries()) overrides.set(key, value);
  try {
    out.options = out.entry->options.resolve(overrides);
  } catch (const OptionError& e) {
    throw ConfigError(fmt::format("stabiliser options: {}", e.what()));
  }
  const StabiliserSettings settings = stabiliser_settings_for(robot);  // ConfigError for a robot without ankles
  try {
    out.stabiliser = out.entry->factory(settings, out.options);
  } catch (const std::invalid_argument& e) {
    throw ConfigError(fmt::format("--stabiliser {}: {}", choice.name, e.what()));
  }
  return out;
}

}  // namespace pedilab

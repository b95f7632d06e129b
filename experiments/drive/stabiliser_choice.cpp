#include "experiments/drive/stabiliser_choice.hpp"

#include <fmt/format.h>

#include "core/config/yaml_reader.hpp"
#include "core/driver/stabiliser_settings_for.hpp"

namespace pedilab {

std::unique_ptr<const Stabiliser> make_stabiliser(const ResolvedStabiliser& resolved, const MujocoRobot& robot) {
  const StabiliserSettings settings = stabiliser_settings_for(robot);  // ConfigError for a robot without ankles
  try {
    return resolved.entry->factory(settings, resolved.options);
  } catch (const std::invalid_argument& e) {  // a combination of options the stabiliser refuses
    throw ConfigError(fmt::format("--stabiliser {}: {}", resolved.entry->name, e.what()));
  }
}

ConfiguredStabiliser configure_stabiliser(const StabiliserChoice& choice, const MujocoRobot& robot,
                                          const Registries& registries) {
  const ResolvedStabiliser resolved = resolve_stabiliser(choice, robot.model().settings(), registries);
  return {resolved.entry, resolved.options, make_stabiliser(resolved, robot)};
}

}  // namespace pedilab

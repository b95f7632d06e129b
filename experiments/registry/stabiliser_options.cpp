#include "experiments/registry/stabiliser_options.hpp"

#include <fmt/format.h>

#include "core/config/option_reader.hpp"
#include "core/config/yaml_reader.hpp"
#include "experiments/registry/choice_options.hpp"

namespace pedilab {

namespace {

std::string known(const Registries& registries) {
  return fmt::format("{}", fmt::join(registries.stabilisers.names(), ", "));
}

// The reason of an OptionError without its leading "key: ".
std::string reason_of(const OptionError& e) {
  const std::string what = e.what();
  const std::string prefix = e.key() + ": ";
  return what.rfind(prefix, 0) == 0 ? what.substr(prefix.size()) : what;
}

const StabiliserRegistry::Entry& robot_entry(const RobotSettings& robot, const Registries& registries) {
  const auto* entry = registries.stabilisers.find(robot.stabiliser->kind);
  if (!entry) {
    throw ConfigError(fmt::format("{}: unknown stabiliser '{}' (known: {})", robot.where("stabiliser.kind"),
                                  robot.stabiliser->kind, known(registries)));
  }
  return *entry;
}

// robot.yaml's options, checked against `entry`'s descriptors.
OptionValues robot_options(const RobotSettings& robot, const StabiliserRegistry::Entry& entry) {
  OptionValues values;
  for (const auto& [key, text] : robot.stabiliser->options) {
    try {
      apply_option_assignment(key + "=" + text, entry.options, values);
    } catch (const OptionError& e) {
      throw ConfigError(fmt::format("{}: {}", robot.where("stabiliser.options." + key), reason_of(e)));
    }
  }
  return values;
}

}  // namespace

std::string default_stabiliser(const RobotSettings& robot) { return robot.stabiliser ? robot.stabiliser->kind : "none"; }

void check_robot_stabiliser(const RobotSettings& robot, const Registries& registries) {
  if (robot.stabiliser) robot_options(robot, robot_entry(robot, registries));
}

ResolvedStabiliser resolve_stabiliser(const StabiliserChoice& choice, const RobotSettings& robot,
                                      const Registries& registries) {
  check_robot_stabiliser(robot, registries);
  ResolvedStabiliser out;
  if (choice.name.empty()) {
    out.entry = robot.stabiliser ? &robot_entry(robot, registries) : &registries.stabilisers.at("none");
  } else {
    out.entry = registries.stabilisers.find(choice.name);
    if (!out.entry) {
      throw ConfigError(fmt::format("--stabiliser: unknown stabiliser '{}' (known: {})", choice.name, known(registries)));
    }
  }
  OptionValues overrides;
  if (robot.stabiliser && robot.stabiliser->kind == out.entry->name) overrides = robot_options(robot, *out.entry);
  out.options = resolve_choice_options(out.entry->options, overrides, choice.assignments, choice.values, "stabiliser");
  return out;
}

}  // namespace pedilab

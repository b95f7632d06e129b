#pragma once
// A layer's options as the command line or an experiment chose them, resolved once for every kind
// of layer (stabilisers, stepping layers): the base overrides (a robot's own, for its stabiliser),
// then each KEY=VALUE assignment, then the values an experiment gave, checked against the
// descriptors. Throws ConfigError naming the flag (`--stabiliser-option: ...`) or the options
// (`stepping options: ...`).

#include <string>
#include <vector>

#include <fmt/format.h>

#include "core/config/option_reader.hpp"
#include "core/config/yaml_reader.hpp"
#include "core/planning/options.hpp"

namespace pedilab {

// `kind` is "stabiliser" or "stepping": the flag is --KIND-option, the message "KIND options".
inline OptionValues resolve_choice_options(const OptionDescriptors& descriptors, OptionValues overrides,
                                           const std::vector<std::string>& assignments, const OptionValues& values,
                                           const std::string& kind) {
  for (const std::string& assignment : assignments) {
    try {
      apply_option_assignment(assignment, descriptors, overrides);
    } catch (const OptionError& e) {
      throw ConfigError(fmt::format("--{}-option: {}", kind, e.what()));
    }
  }
  for (const auto& [key, value] : values.entries()) overrides.set(key, value);
  try {
    return descriptors.resolve(overrides);
  } catch (const OptionError& e) {
    throw ConfigError(fmt::format("{} options: {}", kind, e.what()));
  }
}

}  // namespace pedilab

#pragma once
// The online drives' replan rate as written on the command line, in experiments and in Python:
// "boundary" (at the interval boundaries only: DriveSettings::replan_every empty) or seconds >= 0
// (0: every control tick). Built without the robot too, so experiment files are checked alike.

#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "core/config/yaml_reader.hpp"

namespace pedilab {

// Throws std::invalid_argument ("must be 'boundary' or seconds >= 0 ..., got 'x'").
std::optional<double> parse_replan_every(std::string_view text);
// The seconds given as a number (Python): the same rule and message.
double checked_replan_every(double seconds);
// A YAML list of rates at `path` (an experiment's `replan_every`, the robustness block's): each
// parsed, none twice, the list not empty; fails at the item's line (ConfigError).
std::vector<std::optional<double>> read_replan_rates(const YamlReader& r, const YAML::Node& node,
                                                     const std::string& path);
// "boundary" or the seconds, shortest round trip (results.csv's `replan_every`).
std::string replan_every_label(const std::optional<double>& replan_every);

}  // namespace pedilab

#pragma once
// The online drives' replan rate as written on the command line, in experiments and in Python:
// "boundary" (at the interval boundaries only: DriveSettings::replan_every empty) or seconds >= 0
// (0: every control tick). Built without the robot too, so experiment files are checked alike.

#include <optional>
#include <string>
#include <string_view>

namespace pedilab {

// Throws std::invalid_argument ("must be 'boundary' or seconds >= 0 ..., got 'x'").
std::optional<double> parse_replan_every(std::string_view text);
// "boundary" or the seconds, shortest round trip (results.csv's `replan_every`).
std::string replan_every_label(const std::optional<double>& replan_every);

}  // namespace pedilab

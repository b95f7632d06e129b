#pragma once
// How a scenario is driven: playback (planned beforehand, then tracked: the paper's experiment) or
// online (each interval replanned from the measured COM state).

#include <optional>
#include <string_view>

namespace pedilab {

enum class DriveMode { Playback, Online };

const char* to_string(DriveMode mode);                            // "playback", "online"
std::optional<DriveMode> parse_drive_mode(std::string_view text);  // nullopt if neither

}  // namespace pedilab

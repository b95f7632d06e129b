// Names of the drive modes.
#include "experiments/drive/drive_mode.hpp"

namespace pedilab {

const char* to_string(DriveMode mode) { return mode == DriveMode::Playback ? "playback" : "online"; }

std::optional<DriveMode> parse_drive_mode(std::string_view text) {
  if (text == "playback") return DriveMode::Playback;
  if (text == "online") return DriveMode::Online;
  return std::nullopt;
}

}  // namespace pedilab

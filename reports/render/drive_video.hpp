#pragma once
// A video of a drive in real time: the simulated robot at `fps` frames per second from a camera
// that follows the trunk (side-oblique), with the planned ZMP (blue disc) and the measured ZMP
// (red disc) on the floor, each with its last second as a trail of dots, and the planned support
// soles (green); the feet drawn see-through so the markers under them show.

#include <filesystem>
#include <optional>

#include "core/driver/drive_result.hpp"
#include "reports/render/robot_renderer.hpp"

namespace pedilab {

struct VideoReport {
  std::filesystem::path file;  // the one written (an animated PNG when ffmpeg was missing)
  int frames = 0;
  double seconds = 0.0;  // wall time of rendering and encoding
};

// Throws std::invalid_argument for fps outside 1..120 or a drive without samples,
// std::runtime_error for the encoder or I/O.
VideoReport write_drive_video(RobotRenderer& renderer, const RobotModel& model, const DriveResult& drive,
                              const std::filesystem::path& file, int fps = 30,
                              std::optional<std::filesystem::path> ffmpeg = {});

}  // namespace pedilab

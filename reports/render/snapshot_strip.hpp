#pragma once
// A snapshot strip (cf. the paper's Fig. 8): the robot every `every` seconds, side by side in one
// image, all panels from one fixed camera (side-oblique, one scale) that frames the whole path, so
// the robot moves across the panels as it walks. Each panel is labelled with its time.

#include <filesystem>

#include "reports/render/posture_series.hpp"
#include "reports/render/robot_renderer.hpp"

namespace pedilab {

// A fixed camera seeing every base position of `postures` (and the robot's height above them)
// from `azimuth`, `elevation`, in an image of `size`.
CameraView frame_path(const RobotModel& model, const PostureSeries& postures, RenderSize size, double azimuth = 120.0,
                      double elevation = -15.0);

struct StripReport {
  int panels = 0;
  double seconds = 0.0;  // wall time of the rendering
};

// Renders the strip and writes it as PNG (atomically). Throws std::invalid_argument for every <= 0,
// std::runtime_error for I/O.
StripReport write_snapshot_strip(RobotRenderer& renderer, const RobotModel& model, const PostureSeries& postures,
                                 double every, const std::filesystem::path& png);

}  // namespace pedilab

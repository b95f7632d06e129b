#pragma once
// The renderer of `pedilab plan --whole-body` and `pedilab drive` for their render options
// (render_request.hpp), made before any work.

#include <memory>

#include "experiments/render_request/render_request.hpp"
#include "reports/render/robot_renderer.hpp"

namespace pedilab {

// The renderer when anything is to be rendered, else nullptr. Throws ConfigError for a bad option,
// RenderUnavailable without GL.
inline std::unique_ptr<RobotRenderer> open_renderer(const RobotModel& model, const RenderOptions& options) {
  if (!options.any()) return nullptr;
  return std::make_unique<RobotRenderer>(model, check_render_options(options));
}

}  // namespace pedilab

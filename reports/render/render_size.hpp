#pragma once
// The size of a rendered frame or panel. Apart from the renderer: the render options are parsed
// and checked in every build, also one without the renderer (PEDILAB_WITH_MUJOCO=OFF).

namespace pedilab {

struct RenderSize {
  int width = 640;
  int height = 480;
};
inline constexpr int kMaxRenderSide = 4096;

}  // namespace pedilab

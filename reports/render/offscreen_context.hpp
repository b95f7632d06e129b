#pragma once
// An OpenGL context without a window, a display or a GPU: EGL on Mesa's surfaceless platform
// (software rendering by llvmpipe when there is no GPU). MuJoCo's renderer (mjr_*) draws into its
// own offscreen framebuffer once this context is current on the calling thread.

#include <stdexcept>

namespace pedilab {

// No OpenGL here: no libEGL display, no matching config or context. Its message is one line that
// says what failed; a run that asked for rendering exits 1 on it.
class RenderUnavailable : public std::runtime_error {
  using std::runtime_error::runtime_error;
};

class OffscreenContext {
 public:
  // Creates the context and makes it current on this thread. Throws RenderUnavailable.
  OffscreenContext();
  ~OffscreenContext();
  OffscreenContext(const OffscreenContext&) = delete;
  OffscreenContext& operator=(const OffscreenContext&) = delete;

 private:
  void* display_ = nullptr;  // EGLDisplay
  void* context_ = nullptr;  // EGLContext
};

}  // namespace pedilab

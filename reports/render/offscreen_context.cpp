#include "reports/render/offscreen_context.hpp"

#include <dlfcn.h>

#include <string>

#include <EGL/egl.h>
#include <EGL/eglext.h>
#include <fmt/format.h>

namespace pedilab {

namespace {

[[noreturn]] void unavailable(const std::string& what, EGLint error = EGL_SUCCESS) {
  throw RenderUnavailable(fmt::format("rendering needs OpenGL through EGL (packages libegl1 libegl-mesa0 "
                                      "libgl1-mesa-dri): {}{}",
                                      what, error == EGL_SUCCESS ? "" : fmt::format(" (EGL error 0x{:x})", error)));
}

// libEGL is opened only when something is rendered: a run that renders nothing never loads it
// (nor Mesa), and a machine without it gets the one-line error instead of a loader failure.
struct Egl {
  void* library = nullptr;
  PFNEGLGETPROCADDRESSPROC get_proc_address = nullptr;
  PFNEGLGETERRORPROC get_error = nullptr;
  PFNEGLINITIALIZEPROC initialize = nullptr;
  PFNEGLCHOOSECONFIGPROC choose_config = nullptr;
  PFNEGLBINDAPIPROC bind_api = nullptr;
  PFNEGLCREATECONTEXTPROC create_context = nullptr;
  PFNEGLMAKECURRENTPROC make_current = nullptr;
  PFNEGLDESTROYCONTEXTPROC destroy_context = nullptr;
  PFNEGLTERMINATEPROC terminate = nullptr;
};

template <typename F>
void bind(void* library, const char* name, F& f) {
  f = reinterpret_cast<F>(dlsym(library, name));
  if (f == nullptr) unavailable(fmt::format("libEGL.so.1 has no {}", name));
}

// Loaded once per process and kept (unloading GL drivers is not safe).
const Egl& egl() {
  static const Egl loaded = [] {
    Egl e;
    e.library = dlopen("libEGL.so.1", RTLD_NOW | RTLD_LOCAL);
    if (e.library == nullptr) unavailable("cannot load libEGL.so.1");
    bind(e.library, "eglGetProcAddress", e.get_proc_address);
    bind(e.library, "eglGetError", e.get_error);
    bind(e.library, "eglInitialize", e.initialize);
    bind(e.library, "eglChooseConfig", e.choose_config);
    bind(e.library, "eglBindAPI", e.bind_api);
    bind(e.library, "eglCreateContext", e.create_context);
    bind(e.library, "eglMakeCurrent", e.make_current);
    bind(e.library, "eglDestroyContext", e.destroy_context);
    bind(e.library, "eglTerminate", e.terminate);
    return e;
  }();
  return loaded;
}

// The surfaceless platform needs no display server; eglGetDisplay(EGL_DEFAULT_DISPLAY) would.
EGLDisplay surfaceless_display(const Egl& e) {
  auto get_platform_display =
      reinterpret_cast<PFNEGLGETPLATFORMDISPLAYEXTPROC>(e.get_proc_address("eglGetPlatformDisplayEXT"));
  if (get_platform_display == nullptr) unavailable("no eglGetPlatformDisplayEXT");
  EGLDisplay display = get_platform_display(EGL_PLATFORM_SURFACELESS_MESA, EGL_DEFAULT_DISPLAY, nullptr);
  if (display == EGL_NO_DISPLAY) unavailable("no surfaceless EGL display", e.get_error());
  return display;
}

}  // namespace

OffscreenContext::OffscreenContext() {
  const Egl& e = egl();
  EGLDisplay display = surfaceless_display(e);
  EGLint major = 0;
  EGLint minor = 0;
  if (e.initialize(display, &major, &minor) != EGL_TRUE) unavailable("eglInitialize failed", e.get_error());
  display_ = display;
  try {
    const EGLint attributes[] = {EGL_RED_SIZE,     8, EGL_GREEN_SIZE, 8, EGL_BLUE_SIZE,    8,
                                 EGL_ALPHA_SIZE,   8, EGL_DEPTH_SIZE, 24, EGL_STENCIL_SIZE, 8,
                                 EGL_COLOR_BUFFER_TYPE, EGL_RGB_BUFFER, EGL_SURFACE_TYPE, EGL_PBUFFER_BIT,
                                 EGL_RENDERABLE_TYPE, EGL_OPENGL_BIT, EGL_NONE};
    EGLConfig config = nullptr;
    EGLint configs = 0;
    if (e.choose_config(display, attributes, &config, 1, &configs) != EGL_TRUE || configs < 1) {
      unavailable("no RGBA8 / depth 24 / stencil 8 OpenGL config", e.get_error());
    }
    if (e.bind_api(EGL_OPENGL_API) != EGL_TRUE) unavailable("eglBindAPI(EGL_OPENGL_API) failed", e.get_error());
    EGLContext context = e.create_context(display, config, EGL_NO_CONTEXT, nullptr);
    if (context == EGL_NO_CONTEXT) unavailable("eglCreateContext failed", e.get_error());
    context_ = context;
    if (e.make_current(display, EGL_NO_SURFACE, EGL_NO_SURFACE, context) != EGL_TRUE) {
      unavailable("eglMakeCurrent without a surface failed", e.get_error());
    }
  } catch (...) {
    if (context_ != nullptr) e.destroy_context(display, context_);
    e.terminate(display);
    throw;
  }
}

OffscreenContext::~OffscreenContext() {
  const Egl& e = egl();
  e.make_current(display_, EGL_NO_SURFACE, EGL_NO_SURFACE, EGL_NO_CONTEXT);
  e.destroy_context(display_, context_);
  e.terminate(display_);
}

}  // namespace pedilab

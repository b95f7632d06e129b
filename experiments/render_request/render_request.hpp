#pragma once
// The render options of `pedilab plan --whole-body` and `pedilab drive`: a snapshot strip, a
// video (drive only), the image size. Nothing is rendered unless a file is asked for. The
// options are checked before any work (refused: ConfigError, exit 2); the renderer is made next
// (open_renderer.hpp), also before any work, so a machine without GL fails at once
// (RenderUnavailable, exit 1).

#include <filesystem>
#include <optional>
#include <string_view>
#include <string>

#include "reports/render/render_size.hpp"

namespace pedilab {

struct RenderOptions {
  std::filesystem::path strip;   // --render-strip FILE.png
  double strip_every = 0.2;      // --strip-every [s]
  std::filesystem::path video;   // --render-video FILE.mp4 (or .png: animated PNG)
  std::string size = "640x480";  // --render-size WxH [px]
  int video_fps = 30;

  bool any() const { return !strip.empty() || !video.empty(); }
};

// "WxH" with each side 16..kMaxRenderSide; nullopt otherwise.
std::optional<RenderSize> parse_render_size(std::string_view text);

// Checks every option given (sizes, periods, extensions, that each file's folder exists and is
// writable); throws ConfigError naming the option and the value.
RenderSize check_render_options(const RenderOptions& options);

}  // namespace pedilab

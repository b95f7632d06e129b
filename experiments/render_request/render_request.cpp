#include "experiments/render_request/render_request.hpp"

#include <unistd.h>

#include <charconv>
#include <cmath>

#include <fmt/format.h>

#include "core/config/yaml_reader.hpp"

namespace pedilab {

namespace {

void check_writable_file(const char* option, const std::filesystem::path& file) {
  std::error_code ec;
  if (std::filesystem::is_directory(file, ec)) throw ConfigError(fmt::format("{}: '{}' is a folder", option, file.string()));
  const std::filesystem::path folder = file.parent_path().empty() ? std::filesystem::path(".") : file.parent_path();
  if (!std::filesystem::is_directory(folder, ec)) {
    throw ConfigError(fmt::format("{}: '{}': the folder '{}' does not exist", option, file.string(), folder.string()));
  }
  if (::access(folder.c_str(), W_OK) != 0) {
    throw ConfigError(fmt::format("{}: '{}': the folder '{}' is not writable", option, file.string(), folder.string()));
  }
}

bool parse_side(std::string_view text, int& side) {
  const auto [end, ec] = std::from_chars(text.data(), text.data() + text.size(), side);
  return ec == std::errc() && end == text.data() + text.size();
}

}  // namespace

std::optional<RenderSize> parse_render_size(std::string_view text) {
  const std::size_t x = text.find('x');
  RenderSize size;
  if (x == std::string_view::npos || !parse_side(text.substr(0, x), size.width) ||
      !parse_side(text.substr(x + 1), size.height) || size.width < 16 || size.height < 16 ||
      size.width > kMaxRenderSide || size.height > kMaxRenderSide) {
    return std::nullopt;
  }
  return size;
}

RenderSize check_render_options(const RenderOptions& o) {
  const std::optional<RenderSize> parsed = parse_render_size(o.size);
  if (!parsed) {
    throw ConfigError(fmt::format("--render-size: must be WxH, each 16 to {} pixels, got '{}'", kMaxRenderSide, o.size));
  }
  const RenderSize size = *parsed;
  if (!o.strip.empty()) {
    if (o.strip.extension() != ".png") {
      throw ConfigError(fmt::format("--render-strip: must name a .png file, got '{}'", o.strip.string()));
    }
    check_writable_file("--render-strip", o.strip);
    if (!(o.strip_every > 0.0) || !std::isfinite(o.strip_every)) {
      throw ConfigError(fmt::format("--strip-every: must be > 0 [s], got {}", o.strip_every));
    }
  }
  if (!o.video.empty()) {
    const std::filesystem::path ext = o.video.extension();
    if (ext != ".mp4" && ext != ".png") {
      throw ConfigError(fmt::format("--render-video: must name a .mp4 (or an animated .png) file, got '{}'", o.video.string()));
    }
    check_writable_file("--render-video", o.video);
    if (ext == ".mp4" && (size.width % 2 != 0 || size.height % 2 != 0)) {
      throw ConfigError(fmt::format("--render-size: an MP4 video needs even sides, got '{}'", o.size));
    }
  }
  return size;
}

}  // namespace pedilab

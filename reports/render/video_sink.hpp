#pragma once
// Where video frames go: an MP4 through Debian's ffmpeg (raw RGB frames piped to a child process,
// H.264), or an animated PNG when ffmpeg is missing. Both write to a temporary sibling of the
// target and rename it into place in finish(); without finish() nothing is left behind.

#include <filesystem>
#include <memory>
#include <optional>

#include "reports/render/rgb_image.hpp"

namespace pedilab {

class VideoSink {
 public:
  virtual ~VideoSink() = default;
  virtual void add(const RgbImage& frame) = 0;  // throws std::runtime_error if the encoder failed
  virtual void finish() = 0;
  const std::filesystem::path& path() const { return path_; }  // the file written

 protected:
  std::filesystem::path path_;
};

// The ffmpeg executable on PATH, if any.
std::optional<std::filesystem::path> find_ffmpeg();

// `path` ending in .mp4: ffmpeg (`ffmpeg`, or find_ffmpeg() when empty); without one, an animated
// PNG beside it with the extension .png (VideoSink::path says which). Any other extension: an
// animated PNG at `path`. Sizes must be even for H.264 (the caller checks).
std::unique_ptr<VideoSink> open_video(const std::filesystem::path& path, int width, int height, int frames_per_second,
                                      std::optional<std::filesystem::path> ffmpeg = {});

}  // namespace pedilab

#pragma once
// PNG files written with zlib alone: a still image, and an animated PNG (APNG, the fallback for a
// video when ffmpeg is missing; browsers play it). Both are written atomically: a temporary
// sibling renamed into place. Throw std::runtime_error naming the file on I/O failure.

#include <filesystem>
#include <fstream>

#include "reports/render/rgb_image.hpp"

namespace pedilab {

void write_png(const std::filesystem::path& path, const RgbImage& image);

// Frames of one size appended one at a time; finish() writes the frame count and renames the file
// into place (nothing is left behind without it).
class AnimatedPngWriter {
 public:
  AnimatedPngWriter(std::filesystem::path path, int width, int height, int frames_per_second);
  ~AnimatedPngWriter();
  AnimatedPngWriter(const AnimatedPngWriter&) = delete;
  AnimatedPngWriter& operator=(const AnimatedPngWriter&) = delete;

  void add(const RgbImage& frame);
  void finish();

 private:
  std::filesystem::path path_;
  std::filesystem::path staging_;
  std::ofstream file_;
  int width_;
  int height_;
  int fps_;
  std::uint32_t frames_ = 0;
  std::uint32_t sequence_ = 0;
  std::streampos frame_count_at_ = 0;
  bool finished_ = false;
};

}  // namespace pedilab

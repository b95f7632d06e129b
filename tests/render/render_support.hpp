#pragma once
// What the render tests share: the skip under the sanitizers and image measures.

#include <cstdlib>

#include "reports/render/rgb_image.hpp"

// libEGL (glvnd) and Mesa's llvmpipe are not instrumented: under LeakSanitizer (CI runs with
// detect_leaks=1) their loader, JIT and thread pool report allocations of their own, and a frame
// takes far longer. The sanitizer build (PEDILAB_SANITIZE) skips every test that loads EGL; the
// Release build runs them.
#if defined(PEDILAB_SANITIZED_BUILD)
#define PEDILAB_SKIP_RENDER_UNDER_SANITIZER() \
  GTEST_SKIP() << "loads the uninstrumented libEGL / Mesa llvmpipe: skipped in the sanitizer build"
#else
#define PEDILAB_SKIP_RENDER_UNDER_SANITIZER() static_cast<void>(0)
#endif

namespace pedilab::test {

struct Blob {
  int pixels = 0;
  double centre_x = 0.0;
  double centre_y = 0.0;
};

// The pixels where two images differ by more than a little (any channel), and their centroid.
inline Blob difference_blob(const RgbImage& a, const RgbImage& b) {
  Blob blob;
  for (int y = 0; y < a.height; ++y) {
    for (int x = 0; x < a.width; ++x) {
      const std::uint8_t* p = a.pixel(x, y);
      const std::uint8_t* q = b.pixel(x, y);
      bool differs = false;
      for (int c = 0; c < 3; ++c) differs = differs || std::abs(int(p[c]) - int(q[c])) > 24;
      if (!differs) continue;
      ++blob.pixels;
      blob.centre_x += x;
      blob.centre_y += y;
    }
  }
  if (blob.pixels > 0) {
    blob.centre_x /= blob.pixels;
    blob.centre_y /= blob.pixels;
  }
  return blob;
}

inline double mean_brightness(const RgbImage& image) {
  double sum = 0.0;
  for (std::uint8_t v : image.rgb) sum += v;
  return image.rgb.empty() ? 0.0 : sum / static_cast<double>(image.rgb.size());
}

}  // namespace pedilab::test

#include <filesystem>
#include <fstream>
#include <iterator>
#include <string>
#include <vector>

namespace pedilab::test {

struct PngHeader {
  bool valid = false;
  int width = 0;
  int height = 0;
  int frames = 1;  // an animated PNG's acTL frame count
};

inline std::uint32_t big_endian(const std::vector<unsigned char>& b, std::size_t at) {
  return (std::uint32_t(b[at]) << 24) | (std::uint32_t(b[at + 1]) << 16) | (std::uint32_t(b[at + 2]) << 8) | b[at + 3];
}

// The IHDR's size (and acTL's frame count) of a PNG file, read back byte by byte.
inline PngHeader read_png_header(const std::filesystem::path& file) {
  std::ifstream in(file, std::ios::binary);
  const std::vector<unsigned char> b((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  PngHeader h;
  const unsigned char signature[8] = {0x89, 'P', 'N', 'G', '\r', '\n', 0x1a, '\n'};
  if (b.size() < 45 || !std::equal(signature, signature + 8, b.begin()) || std::string(b.begin() + 12, b.begin() + 16) != "IHDR") {
    return h;
  }
  h.valid = true;
  h.width = static_cast<int>(big_endian(b, 16));
  h.height = static_cast<int>(big_endian(b, 20));
  if (std::string(b.begin() + 37, b.begin() + 41) == "acTL") h.frames = static_cast<int>(big_endian(b, 41));
  return h;
}

}  // namespace pedilab::test

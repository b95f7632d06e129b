#pragma once
// An 8-bit RGB image, rows top to bottom.

#include <cstdint>
#include <vector>

namespace pedilab {

struct RgbImage {
  int width = 0;
  int height = 0;
  std::vector<std::uint8_t> rgb;  // width * height * 3

  RgbImage() = default;
  RgbImage(int w, int h) : width(w), height(h), rgb(static_cast<std::size_t>(w) * static_cast<std::size_t>(h) * 3, 0) {}
  const std::uint8_t* pixel(int x, int y) const { return rgb.data() + 3 * (static_cast<std::size_t>(y) * width + x); }
  std::uint8_t* pixel(int x, int y) { return rgb.data() + 3 * (static_cast<std::size_t>(y) * width + x); }
};

// Images of one height side by side (left to right), each left edge marked by a thin grey line.
RgbImage side_by_side(const std::vector<RgbImage>& panels);

}  // namespace pedilab

#include "reports/render/rgb_image.hpp"

#include <cstring>
#include <stdexcept>

namespace pedilab {

RgbImage side_by_side(const std::vector<RgbImage>& panels) {
  if (panels.empty()) return {};
  const int height = panels.front().height;
  int width = 0;
  for (const RgbImage& p : panels) {
    if (p.height != height) throw std::invalid_argument("side_by_side: panels of different heights");
    width += p.width;
  }
  RgbImage out(width, height);
  int x0 = 0;
  for (const RgbImage& p : panels) {
    for (int y = 0; y < height; ++y) std::memcpy(out.pixel(x0, y), p.pixel(0, y), static_cast<std::size_t>(p.width) * 3);
    if (x0 > 0) {
      for (int y = 0; y < height; ++y) std::memset(out.pixel(x0, y), 150, 3);
    }
    x0 += p.width;
  }
  return out;
}

}  // namespace pedilab

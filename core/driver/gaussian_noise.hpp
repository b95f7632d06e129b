#pragma once
// Standard normal numbers from a seed, the same sequence with every standard library: the bits of
// std::mt19937_64 (whose sequence the standard fixes) through the Box-Muller transform
// (std::normal_distribution's algorithm is each library's own). No allocation.

#include <cmath>
#include <cstdint>
#include <numbers>
#include <random>

namespace pedilab {

class GaussianNoise {
 public:
  explicit GaussianNoise(std::uint64_t seed = 0) : bits_(seed) {}

  void seed(std::uint64_t seed) {
    bits_.seed(seed);
    has_spare_ = false;
  }

  double next() {
    if (has_spare_) {
      has_spare_ = false;
      return spare_;
    }
    // u1 in (0, 1] keeps the logarithm finite; 53 bits: every double of the interval's grid.
    const double u1 = static_cast<double>((bits_() >> 11) + 1) * 0x1p-53;
    const double u2 = static_cast<double>(bits_() >> 11) * 0x1p-53;
    const double r = std::sqrt(-2.0 * std::log(u1));
    const double angle = 2.0 * std::numbers::pi * u2;
    spare_ = r * std::sin(angle);
    has_spare_ = true;
    return r * std::cos(angle);
  }

 private:
  std::mt19937_64 bits_;
  bool has_spare_ = false;
  double spare_ = 0.0;
};

}  // namespace pedilab

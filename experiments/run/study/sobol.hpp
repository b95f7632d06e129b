#pragma once
// Sobol's low-discrepancy sequence in up to kMaxSobolDimensions dimensions (Bratley & Fox's
// gray-code construction, Joe & Kuo's direction numbers), for the study's `sobol` sampler.

#include <array>
#include <cstdint>
#include <vector>

namespace pedilab {

inline constexpr int kMaxSobolDimensions = 21;

class SobolSequence {
 public:
  // Throws std::invalid_argument for dimensions outside [1, kMaxSobolDimensions].
  explicit SobolSequence(int dimensions);

  // The next point in [0, 1)^d; the first is the origin (callers usually skip it).
  const std::vector<double>& next();
  int dimensions() const { return dimensions_; }

 private:
  static constexpr int kBits = 52;
  int dimensions_;
  std::uint64_t index_ = 0;
  std::vector<std::array<std::uint64_t, kBits>> directions_;  // per dimension, scaled to kBits bits
  std::vector<std::uint64_t> state_;
  std::vector<double> point_;
};

}  // namespace pedilab

#include "core/metrics/timing.hpp"

#include <algorithm>
#include <cmath>
#include <vector>

namespace pedilab {

TimingSummary summarize_times(std::span<const double> seconds) {
  TimingSummary s;
  s.count = static_cast<int>(seconds.size());
  if (seconds.empty()) return s;
  std::vector<double> sorted(seconds.begin(), seconds.end());
  std::sort(sorted.begin(), sorted.end());
  const auto at = [&](double q) {  // nearest-rank quantile
    const auto rank = static_cast<std::size_t>(std::ceil(q * static_cast<double>(sorted.size())));
    return sorted[std::clamp<std::size_t>(rank, 1, sorted.size()) - 1];
  };
  s.median = sorted.size() % 2 ? sorted[sorted.size() / 2]
                               : 0.5 * (sorted[sorted.size() / 2 - 1] + sorted[sorted.size() / 2]);
  s.p99 = at(0.99);
  s.max = sorted.back();
  return s;
}

}  // namespace pedilab

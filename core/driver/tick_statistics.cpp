#include "core/driver/tick_statistics.hpp"

#include <algorithm>
#include <cmath>
#include <numeric>
#include <vector>

namespace pedilab {

namespace {

// Nearest rank: the smallest value with at least a share q of the sample at or below it.
double nearest_rank(const std::vector<double>& sorted, double q) {
  const auto n = static_cast<double>(sorted.size());
  const auto rank = static_cast<std::size_t>(std::max(1.0, std::ceil(q * n)));
  return sorted[std::min(rank, sorted.size()) - 1];
}

}  // namespace

TickStatistics tick_statistics(std::span<const double> seconds, double deadline) {
  TickStatistics s;
  s.deadline = deadline;
  if (seconds.empty()) return s;
  std::vector<double> sorted(seconds.begin(), seconds.end());
  std::sort(sorted.begin(), sorted.end());
  s.count = sorted.size();
  s.p50 = nearest_rank(sorted, 0.5);
  s.p99 = nearest_rank(sorted, 0.99);
  s.p999 = nearest_rank(sorted, 0.999);
  s.max = sorted.back();
  s.mean = std::accumulate(sorted.begin(), sorted.end(), 0.0) / static_cast<double>(sorted.size());
  s.over_deadline = static_cast<std::size_t>(sorted.end() - std::upper_bound(sorted.begin(), sorted.end(), deadline));
  return s;
}

double boundary_tick_max(const DriveResult& result) {
  double longest = 0.0;
  for (const IntervalRecord& r : result.intervals) {
    const auto tick = static_cast<std::size_t>(std::lround(r.start_time / result.control_period));
    if (r.T > 0.0 && tick < result.tick_seconds.size()) longest = std::max(longest, result.tick_seconds[tick]);
  }
  return longest;
}

PredictionError plan_ahead_prediction_error(const DriveResult& result) {
  PredictionError e;
  for (const IntervalRecord& r : result.intervals) {
    if (!r.planned_ahead || r.T <= 0.0) continue;
    ++e.intervals;
    e.position = std::max(e.position, (r.planned_start.position - r.measured_start.position).norm());
    e.velocity = std::max(e.velocity, (r.planned_start.velocity - r.measured_start.velocity).norm());
  }
  return e;
}

}  // namespace pedilab

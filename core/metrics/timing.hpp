#pragma once
// Summary of measured durations (planner solve times): median and tail.

#include <span>

namespace pedilab {

struct TimingSummary {
  double median = 0.0;  // [s]
  double p99 = 0.0;
  double max = 0.0;
  int count = 0;
};

TimingSummary summarize_times(std::span<const double> seconds);

}  // namespace pedilab

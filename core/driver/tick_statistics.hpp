#pragma once
// The distribution of a drive's control-tick times against a deadline (the control period): the
// nearest-rank quantiles a real-time budget is judged by, the largest tick and how many ticks
// missed the deadline.

#include <cstddef>
#include <span>

#include "core/driver/drive_result.hpp"

namespace pedilab {

struct TickStatistics {
  std::size_t count = 0;
  double p50 = 0.0;   // [s]
  double p99 = 0.0;
  double p999 = 0.0;
  double max = 0.0;
  double mean = 0.0;
  double deadline = 0.0;          // [s]
  std::size_t over_deadline = 0;  // ticks longer than the deadline
};

// Allocates (a sorted copy): never call it inside the loop being measured. All zero if empty.
TickStatistics tick_statistics(std::span<const double> seconds, double deadline);

// The longest of a drive's boundary ticks (each interval's first) [s]: where planning happens.
double boundary_tick_max(const DriveResult& result);

// What planning ahead costs: the largest gap between the predicted state an interval was planned
// from (the previous plan's end) and the measured one at its boundary, over the planned-ahead
// intervals driven (all zero if none).
struct PredictionError {
  double position = 0.0;  // [m]
  double velocity = 0.0;  // [m/s]
  int intervals = 0;
};
PredictionError plan_ahead_prediction_error(const DriveResult& result);

}  // namespace pedilab

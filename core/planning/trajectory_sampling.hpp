#pragma once
// Samples a planned sequence of intervals on a global clock: every dt, plus every interval start
// and end. A seam time belongs to the interval that starts there (its sample carries the new
// interval's ZMP); the end of the last interval is the final sample.

#include <span>
#include <vector>

#include "core/geometry/support_region.hpp"
#include "core/planning/interval_plan.hpp"

namespace pedilab {

struct TimedSample {
  double t = 0.0;          // global time [s]
  int interval = 0;        // index of the interval the sample belongs to
  double local_t = 0.0;    // time within that interval
  PlanSample plan;
  double zmp_margin = 0.0;  // signed distance of the planned ZMP to the support region [m]
};

// Global start time of each interval (t0_k = T_0 + ... + T_{k-1}).
std::vector<double> interval_start_times(std::span<const IntervalPlan> plans);

// Fills `out` (cleared first). dt > 0.
void sample_plans(std::span<const IntervalPlan> plans, double dt, const SoleGeometry& sole,
                  std::vector<TimedSample>& out);

}  // namespace pedilab

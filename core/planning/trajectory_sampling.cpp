#include "core/planning/trajectory_sampling.hpp"

#include <cmath>
#include <stdexcept>

namespace pedilab {

std::vector<double> interval_start_times(std::span<const IntervalPlan> plans) {
  std::vector<double> t0(plans.size(), 0.0);
  for (std::size_t k = 1; k < plans.size(); ++k) t0[k] = t0[k - 1] + plans[k - 1].T;
  return t0;
}

void sample_plans(std::span<const IntervalPlan> plans, double dt, const SoleGeometry& sole,
                  std::vector<TimedSample>& out) {
  if (!(dt > 0.0)) throw std::invalid_argument("sample_plans: dt must be > 0");
  out.clear();
  if (plans.empty()) return;
  const std::vector<double> t0 = interval_start_times(plans);
  // Grid points closer than this to an interval boundary are merged into it.
  const double merge = 1e-9 * dt;
  auto emit = [&](std::size_t k, double local) {
    const IntervalPlan& plan = plans[k];
    TimedSample s;
    s.t = t0[k] + local;
    s.interval = static_cast<int>(k);
    s.local_t = local;
    s.plan = plan.sample(local);
    s.zmp_margin = plan.support_region(local, sole).signed_distance(s.plan.zmp);
    out.push_back(s);
  };
  for (std::size_t k = 0; k < plans.size(); ++k) {
    const double start = t0[k];
    const double end = start + plans[k].T;
    emit(k, 0.0);
    // Grid points n dt strictly inside (start, end).
    for (auto n = static_cast<long>(std::floor(start / dt)) + 1;; ++n) {
      const double t = static_cast<double>(n) * dt;
      if (t >= end - merge) break;
      if (t > start + merge) emit(k, t - start);
    }
  }
  emit(plans.size() - 1, plans.back().T);
}

}  // namespace pedilab

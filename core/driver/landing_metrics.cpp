// Touchdowns against the plan's seams and bounces, from the recorded contact states.
#include "core/driver/landing_metrics.hpp"

#include <algorithm>
#include <cmath>

namespace pedilab {

namespace {

std::size_t index_of(StepFoot f) { return f == StepFoot::Left ? 0 : 1; }

// The first sample at or after `from` whose contact state of `foot` is `contact` (size if none),
// among the samples of the motion (and the hold, for a landing after the last seam).
std::size_t first_with(const std::vector<DriveSample>& samples, std::size_t from, StepFoot foot, bool contact,
                       int only_interval = -1) {
  for (std::size_t i = from; i < samples.size(); ++i) {
    const DriveSample& s = samples[i];
    if (only_interval >= 0 && (s.interval != only_interval || s.holding)) continue;
    if (s.contact[index_of(foot)] == contact) return i;
  }
  return samples.size();
}

}  // namespace

LandingMetrics measure_landings(const DriveResult& r, double weight) {
  LandingMetrics m;
  const std::vector<DriveSample>& samples = r.samples;
  std::size_t cursor = 0;  // the intervals' samples come in order
  double error_sum = 0.0, peak_sum = 0.0, total_sum = 0.0;
  for (const IntervalRecord& interval : r.intervals) {
    if (interval.T <= 0.0) continue;  // not reached
    while (cursor < samples.size() && samples[cursor].interval < interval.index) ++cursor;
    if (interval.foot == StepFoot::Stay) continue;
    Touchdown t;
    t.interval = interval.index;
    t.foot = interval.foot;
    t.planned_time = interval.start_time + (interval.planned_T > 0.0 ? interval.planned_T : interval.T);
    const std::size_t lift = first_with(samples, cursor, t.foot, false, interval.index);
    if (lift < samples.size()) {
      const std::size_t f = index_of(t.foot);
      t.lift_off_time = samples[lift].contact_since[f];
      const double midpoint = 0.5 * (t.lift_off_time + t.planned_time);
      std::size_t land = first_with(samples, lift, t.foot, true);
      while (land < samples.size() && samples[land].contact_since[f] < midpoint) {
        ++m.lift_off_retouches;
        land = first_with(samples, first_with(samples, land, t.foot, false), t.foot, true);
      }
      if (land < samples.size()) {
        t.measured_time = samples[land].contact_since[f];
        t.peak_force = t.peak_sensed_force = t.peak_total_force = -INFINITY;
        for (std::size_t i = land; i < samples.size() && samples[i].planned.t <= t.measured_time + kImpactWindow + 1e-9;
             ++i) {
          const DriveSample& s = samples[i];
          const bool left = t.foot == StepFoot::Left;
          t.peak_force = std::max(t.peak_force, left ? s.left_force : s.right_force);
          t.peak_sensed_force = std::max(t.peak_sensed_force, left ? s.left_sensed_force : s.right_sensed_force);
          t.peak_total_force = std::max(t.peak_total_force, s.left_force + s.right_force);
        }
      }
    }
    if (t.landed()) {
      ++m.landed;
      const double e = t.timing_error();
      error_sum += e;
      if (std::abs(e) > std::abs(m.timing_error_max)) m.timing_error_max = e;
      peak_sum += t.peak_force / weight;
      m.peak_force_max = std::max(m.peak_force_max, t.peak_force / weight);
      m.peak_sensed_force_max = std::max(m.peak_sensed_force_max, t.peak_sensed_force / weight);
      total_sum += t.peak_total_force / weight;
      m.peak_total_force_max = std::max(m.peak_total_force_max, t.peak_total_force / weight);
    } else {
      ++m.missed;
    }
    m.touchdowns.push_back(t);
  }
  if (m.landed > 0) {
    m.timing_error_mean = error_sum / m.landed;
    m.peak_force_mean = peak_sum / m.landed;
    m.peak_total_force_mean = total_sum / m.landed;
  }
  // Bounces from the sensed forces themselves: the detector's lift-off dwell hides them.
  const double off = r.contact.off_share * weight;
  double run = 0.0;
  for (const DriveSample& s : samples) {
    const bool airborne = !s.holding && s.left_sensed_force < off && s.right_sensed_force < off;
    if (airborne) {
      if (run == 0.0) ++m.bounces;
      run += r.control_period;
      m.bounce_time += r.control_period;
      m.bounce_max = std::max(m.bounce_max, run);
    } else {
      run = 0.0;
    }
  }
  return m;
}

}  // namespace pedilab

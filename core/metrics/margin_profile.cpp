// Exact figures of a piecewise-linear margin, and its time-weighted percentile by bisection.
#include "core/metrics/margin_profile.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include <fmt/format.h>

namespace pedilab {

namespace {

// The share of a linear stretch from m0 to m1 on which the margin is below `level`.
double share_below(double m0, double m1, double level) {
  const double lo = std::min(m0, m1), hi = std::max(m0, m1);
  if (level <= lo) return 0.0;
  if (level >= hi) return 1.0;
  return (level - lo) / (hi - lo);
}

void require_finite_duration(double duration) {
  if (!(duration >= 0.0) || !std::isfinite(duration)) {
    throw std::domain_error(fmt::format("margin profile: stretch duration {} is not a finite time >= 0", duration));
  }
}

}  // namespace

double stretch_outside_time(const MarginStretch& s) { return s.duration * share_below(s.start, s.end, 0.0); }

double stretch_violation_integral(const MarginStretch& s) {
  const double a = std::max(0.0, -s.start), b = std::max(0.0, -s.end);
  if (a == 0.0 && b == 0.0) return 0.0;
  if (s.start < 0.0 && s.end < 0.0) return 0.5 * s.duration * (a + b);
  // One end outside: a triangle over the outside part of the line.
  return 0.5 * stretch_outside_time(s) * std::max(a, b);
}

void MarginProfile::clear() {
  stretches_.clear();
  violation_time_ = violation_integral_ = undefined_time_ = defined_time_ = 0.0;
  least_ = std::numeric_limits<double>::infinity();
  greatest_ = -std::numeric_limits<double>::infinity();
}

void MarginProfile::add(double duration, double start_margin, double end_margin) {
  require_finite_duration(duration);
  if (!std::isfinite(start_margin) || !std::isfinite(end_margin)) {
    throw std::domain_error(
        fmt::format("margin profile: margin {} .. {} is not finite (a ZMP that is NaN)", start_margin, end_margin));
  }
  const MarginStretch s{duration, start_margin, end_margin};
  stretches_.push_back(s);
  violation_time_ += stretch_outside_time(s);
  violation_integral_ += stretch_violation_integral(s);
  defined_time_ += duration;
  least_ = std::min({least_, start_margin, end_margin});
  greatest_ = std::max({greatest_, start_margin, end_margin});
}

void MarginProfile::add_undefined(double duration) {
  require_finite_duration(duration);
  violation_time_ += duration;
  undefined_time_ += duration;
}

double MarginProfile::percentile(double fraction) const {
  if (stretches_.empty()) return std::numeric_limits<double>::infinity();
  if (!(defined_time_ > 0.0)) return least_;
  const double wanted = std::clamp(fraction, 0.0, 1.0) * defined_time_;
  const auto time_below = [&](double level) {
    double t = 0.0;
    for (const MarginStretch& s : stretches_) t += s.duration * share_below(s.start, s.end, level);
    return t;
  };
  // time_below is continuous and non-decreasing in the level: bisect to 0.1 nm.
  double lo = least_, hi = greatest_;
  for (int i = 0; i < 64 && hi - lo > 1e-10; ++i) {
    const double mid = 0.5 * (lo + hi);
    (time_below(mid) < wanted ? lo : hi) = mid;
  }
  return 0.5 * (lo + hi);
}

}  // namespace pedilab

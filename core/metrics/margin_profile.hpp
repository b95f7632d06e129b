#pragma once
// A signed ZMP margin to the support region known at sample times and taken as linear between two
// samples of the same smooth stretch: the continuous violation figures of the inverse-dynamics and
// the driven ZMP (and the percentile of the LIPM margin on its fine grid).
//   time outside      = measure{t : margin(t) < 0}
//   violation integral = integral of max(0, -margin(t)) dt
// both exact for the piecewise-linear margin (a stretch whose margin changes sign is split at the
// root of its line). A jump of the margin between stretches (a seam, a lift-off) takes no time.
// A stretch with no ZMP at an end (the ground carries nothing) counts as outside for its whole
// duration, adds no depth (none is defined) and is left out of the percentile and least margin.

#include <limits>
#include <vector>

namespace pedilab {

// Violation integrals are reported in mm s (results.csv, metrics.json) and computed in m s.
inline constexpr double kMillimetreSecondsPerMetreSecond = 1e3;

struct MarginStretch {
  double duration = 0.0;  // [s]
  double start = 0.0;     // signed margin at its start, positive inside [m]
  double end = 0.0;       // at its end [m]
};

// Of one linear stretch: the time with margin < 0 [s] and the integral of max(0, -margin) [m s].
double stretch_outside_time(const MarginStretch& s);
double stretch_violation_integral(const MarginStretch& s);

class MarginProfile {
 public:
  void clear();  // keeps the storage
  void reserve(std::size_t stretches) { stretches_.reserve(stretches); }

  // Throws std::domain_error for a non-finite margin or a negative or non-finite duration: a NaN
  // never becomes a figure.
  void add(double duration, double start_margin, double end_margin);
  void add_undefined(double duration);

  double violation_time() const { return violation_time_; }            // [s], undefined time included
  double violation_integral() const { return violation_integral_; }    // [m s]
  double undefined_time() const { return undefined_time_; }            // [s]
  double defined_time() const { return defined_time_; }                // [s]
  // Least margin at a stretch end [m]; +infinity without any defined stretch.
  double least() const { return least_; }
  // The margin m such that the margin is below m for `fraction` of the defined time (time-weighted,
  // of the piecewise-linear margin) [m]; the least margin if the defined time is zero, +infinity
  // without any defined stretch. fraction in [0, 1].
  double percentile(double fraction) const;

 private:
  std::vector<MarginStretch> stretches_;
  double violation_time_ = 0.0;
  double violation_integral_ = 0.0;
  double undefined_time_ = 0.0;
  double defined_time_ = 0.0;
  double least_ = std::numeric_limits<double>::infinity();
  double greatest_ = -std::numeric_limits<double>::infinity();
};

}  // namespace pedilab

#pragma once
// A mean with its confidence interval from Student's t: what an ensemble's driven metrics report
// (experiments/run/stages/ensemble_columns.hpp). The t interval assumes the trials' values are
// independent draws (they are: one trial's disturbances never depend on another's) and that their
// mean is near normal; with a handful of trials it is wide, as it should be.

#include <span>

namespace pedilab {

// The two-sided quantile t such that P(|T| < t) = `confidence` for Student's t with `df` >= 1
// degrees of freedom: from the closed form of the distribution for integer df (Abramowitz &
// Stegun 26.7.3-4), inverted by bisection to double precision.
double student_t_quantile(double confidence, int df);

// The two-sided p-value of a t statistic with `df` >= 1 degrees of freedom: P(|T| >= |t|).
double student_t_p_value(double t, int df);

// The paired t-test of a - b (same length, at least two pairs): its two-sided p-value; with no
// spread in the differences, 1 if they are all 0 and 0 if they all are the same nonzero amount.
double paired_t_test_p(std::span<const double> a, std::span<const double> b);

struct MeanInterval {
  int count = 0;
  double mean = 0.0;  // NaN for no value
  double low = 0.0, high = 0.0;  // NaN below two values
};

// The mean of `values` and its t interval, mean -/+ t(confidence, n - 1) s / sqrt(n) (95 % unless
// told: a 90 % one is the two one-sided tests' interval of an equivalence test at 5 %).
MeanInterval mean_interval(std::span<const double> values, double confidence = 0.95);

}  // namespace pedilab

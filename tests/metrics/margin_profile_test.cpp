// The piecewise-linear margin: time outside, violation integral and percentile against hand cases.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <stdexcept>

#include "core/metrics/margin_profile.hpp"

namespace pedilab {
namespace {

TEST(MarginStretch, InsideOutsideAndCrossingLines) {
  EXPECT_EQ(stretch_outside_time({0.1, 0.002, 0.001}), 0.0);
  EXPECT_EQ(stretch_violation_integral({0.1, 0.002, 0.001}), 0.0);
  // Both ends outside: a trapezoid.
  EXPECT_DOUBLE_EQ(stretch_outside_time({0.1, -0.002, -0.004}), 0.1);
  EXPECT_NEAR(stretch_violation_integral({0.1, -0.002, -0.004}), 0.1 * 0.003, 1e-18);
  // 0.003 -> -0.001 over 0.2 s: the line crosses at 0.15 s; a triangle 0.05 s by 0.001 m.
  EXPECT_NEAR(stretch_outside_time({0.2, 0.003, -0.001}), 0.05, 1e-15);
  EXPECT_NEAR(stretch_violation_integral({0.2, 0.003, -0.001}), 0.5 * 0.05 * 0.001, 1e-18);
  EXPECT_NEAR(stretch_outside_time({0.2, -0.001, 0.003}), 0.05, 1e-15);
  // On the boundary is inside; from it outward the whole stretch is outside.
  EXPECT_EQ(stretch_outside_time({0.1, 0.0, 0.0}), 0.0);
  EXPECT_DOUBLE_EQ(stretch_outside_time({0.1, 0.0, -0.002}), 0.1);
  EXPECT_NEAR(stretch_violation_integral({0.1, 0.0, -0.002}), 0.5 * 0.1 * 0.002, 1e-18);
}

TEST(MarginProfile, SumsStretchesAndCountsMissingZmpsAsOutsideWithoutDepth) {
  MarginProfile p;
  p.add(0.2, 0.003, -0.001);   // 0.05 s outside, 2.5e-5 m s
  p.add(0.1, -0.001, -0.001);  // 0.1 s, 1e-4 m s
  p.add_undefined(0.03);
  EXPECT_NEAR(p.violation_time(), 0.05 + 0.1 + 0.03, 1e-15);
  EXPECT_NEAR(p.violation_integral(), 2.5e-5 + 1e-4, 1e-18);
  EXPECT_NEAR(p.defined_time(), 0.3, 1e-15);
  EXPECT_NEAR(p.undefined_time(), 0.03, 1e-15);
  EXPECT_DOUBLE_EQ(p.least(), -0.001);
  p.clear();
  EXPECT_EQ(p.violation_time(), 0.0);
  EXPECT_EQ(p.least(), std::numeric_limits<double>::infinity());
  EXPECT_EQ(p.percentile(0.05), std::numeric_limits<double>::infinity());
}

TEST(MarginProfile, PercentileIsTimeWeightedOnTheLines) {
  MarginProfile ramp;
  ramp.add(2.0, -1.0, 1.0);  // uniform over [-1, 1]
  EXPECT_NEAR(ramp.percentile(0.05), -0.9, 1e-9);
  EXPECT_NEAR(ramp.percentile(0.5), 0.0, 1e-9);
  // 0.9 s at 0.01 m, 0.1 s at -0.02 m: 5 % of the time is spent at -0.02, so that is the p5.
  MarginProfile steps;
  steps.add(0.9, 0.01, 0.01);
  steps.add(0.1, -0.02, -0.02);
  EXPECT_NEAR(steps.percentile(0.05), -0.02, 1e-9);
  EXPECT_NEAR(steps.percentile(0.5), 0.01, 1e-9);
  // Zero duration: the least value.
  MarginProfile point;
  point.add(0.0, 0.004, 0.002);
  EXPECT_EQ(point.percentile(0.05), 0.002);
}

TEST(MarginProfile, RefusesNaNsAndNegativeDurations) {
  MarginProfile p;
  EXPECT_THROW(p.add(0.1, std::nan(""), 0.0), std::domain_error);
  EXPECT_THROW(p.add(0.1, 0.0, std::numeric_limits<double>::infinity()), std::domain_error);
  EXPECT_THROW(p.add(-0.1, 0.0, 0.0), std::domain_error);
  EXPECT_THROW(p.add_undefined(std::nan("")), std::domain_error);
}

}  // namespace
}  // namespace pedilab

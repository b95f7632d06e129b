#include "baselines/spline/spline_zmp_options.hpp"

#include <algorithm>

#include <fmt/format.h>

namespace pedilab {

OptionsSchema<SplineZmpOptions> spline_zmp_options_schema() {
  OptionsSchema<SplineZmpOptions> s;
  // The lower end of single_support_share and the upper ends of centring and smoothness are where
  // the shipped scenarios stop solving, with every one of the four solvers (the formulation's
  // limit; tests/conformance/option_range_test.cpp): the ZMP in the support sole from 0.15 T or
  // earlier, or pulled onto the footstep reference (centring 30) or held nearly straight
  // (smoothness 100) that hard, leaves the goal terms too little of the ZMP to hold the LIPM's
  // unstable mode, and every scenario's COM left the leg's reach of the support.
  s.real("single_support_share", &SplineZmpOptions::single_support_share,
         {.lower = 0.16, .upper = 0.95, .doc = "L/R steps: share of T from which the ZMP must be in the support sole"});
  s.real("support_margin", &SplineZmpOptions::support_margin,
         {.lower = 0.0, .upper = 0.03, .unit = "m",
          .doc = "kept from every support-region edge at every constraint sample (less than half the sole)"});
  s.real("centring", &SplineZmpOptions::centring,
         {.lower = 0.0, .upper = 20.0,
          .doc = "weight of the ZMP's mean squared distance from the footstep reference", .log_scale = true});
  s.real("smoothness", &SplineZmpOptions::smoothness,
         {.lower = 0.0, .upper = 50.0, .doc = "weight of the normalised ZMP curvature term", .log_scale = true});
  return s;
}

void check_spline_zmp_options(const SplineZmpOptions& options, const SoleGeometry& sole) {
  const double half_side = 0.5 * std::min(sole.length, sole.width);
  if (!(options.support_margin >= 0.0) || !(options.support_margin < half_side)) {
    throw std::invalid_argument(fmt::format(
        "support_margin: {} m leaves no support sole (it must be in [0, {}) m, half the sole's shorter side)",
        options.support_margin, half_side));
  }
  if (!(options.single_support_share > 0.0 && options.single_support_share < 1.0) ||
      !(options.centring >= 0.0) || !(options.smoothness >= 0.0)) {
    throw std::invalid_argument("spline ZMP: single_support_share in (0, 1), centring and smoothness >= 0");
  }
  // The goal terms weigh the two ZMP ends and the COM end state only: without either term the
  // interior knots would be undetermined (a singular Hessian).
  if (!(options.centring > 0.0 || options.smoothness > 0.0)) {
    throw std::invalid_argument("centring, smoothness: at least one must be > 0 to determine the interior knots");
  }
}

}  // namespace pedilab

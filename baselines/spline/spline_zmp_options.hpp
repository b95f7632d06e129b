#pragma once
// The options of the spline-ZMP planners (nlp-ipopt, nlp-nlopt, nls-ceres): defaults here, ranges
// and documentation in the schema (spline_zmp_options.cpp), which the registry and `pedilab list
// --options` show.

#include "core/planning/options.hpp"

namespace pedilab {

struct SplineZmpOptions {
  // L/R: the ZMP in the support sole from this share of T on. With 0.2 T the step variation's
  // outward step could not catch a COM moving away from the support foot and diverged; 0.35 and
  // 0.5 plan all four scenarios to within 2 mm of their goals, 0.35 with the smaller excursions.
  double single_support_share = 0.35;
  double smoothness = 1e-4;           // weight of the normalised curvature term (dimensionless)
};

OptionsSchema<SplineZmpOptions> spline_zmp_options_schema();

}  // namespace pedilab

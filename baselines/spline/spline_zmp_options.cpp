#include "baselines/spline/spline_zmp_options.hpp"

namespace pedilab {

OptionsSchema<SplineZmpOptions> spline_zmp_options_schema() {
  OptionsSchema<SplineZmpOptions> s;
  s.real("single_support_share", &SplineZmpOptions::single_support_share,
         {.lower = 0.05, .upper = 0.95, .doc = "L/R steps: share of T from which the ZMP must be in the support sole"});
  s.real("smoothness", &SplineZmpOptions::smoothness,
         {.lower = 0.0, .upper = 1e3, .doc = "weight of the normalised ZMP curvature term", .log_scale = true});
  return s;
}

}  // namespace pedilab

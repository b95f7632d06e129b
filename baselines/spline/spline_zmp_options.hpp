#pragma once
// The options of the spline-ZMP planners (nlp-ipopt, nlp-nlopt, nls-ceres, nlp-qp): defaults here,
// ranges and documentation in the schema (spline_zmp_options.cpp), which the registry and `pedilab
// list --options` show. The defaults come from a small screen (nlp-qp on the shipped scenarios:
// margin 0-12.5 mm, centring 0-1, smoothness 1e-5-1e-2; LIPM goals and the simulated robot in
// playback and online), see each; a tuning study with the same budget as every other family's is
// meant to replace them.

#include <stdexcept>

#include "core/geometry/support_region.hpp"
#include "core/planning/options.hpp"

namespace pedilab {

struct SplineZmpOptions {
  // L/R: the ZMP in the support sole from this share of T on. With 0.2 T the step variation's
  // outward step could not catch a COM moving away from the support foot and diverged; 0.35 and
  // 0.5 plan all scenarios to within 2 mm of their goals, 0.35 with the smaller excursions. With
  // the margin and centring below, 0.25 lost the step variation on the simulated robot (IK), 0.35
  // and 0.5 complete every shipped scenario, walk-long included.
  double single_support_share = 0.35;
  // [m] kept from every support-region edge at every constraint sample. 10 mm: the LIPM ignores
  // the legs' own dynamics, and the inverse-dynamics ZMP of even bcr's plans deviates from the
  // planned one by 8-11 mm RMS; a plan parked on the sole edges cannot absorb that (without a
  // margin the spline planners fell on walk-long, played back and online).
  double support_margin = 0.01;
  // Weight of the ZMP's mean squared distance from the footstep reference (the kicking sole centre
  // moving to the support sole centre by single_support_share T, then held; S: the COM target).
  // 0.1: a ZMP 1 cm from the reference on average costs a tenth of a 1 cm COM goal miss at q3 = 1,
  // enough to hold the interior knots (which the goal terms hardly see) off the edges, too little
  // to overrule the goals; 1 moved the COM goals by 15 mm and, with the margin, let the step
  // variation's lateral sway diverge; 0.3 lost side-step or the step variation on the robot.
  double centring = 0.1;
  // Weight of the normalised ZMP curvature term. With the centring term holding the interior knots,
  // 1e-4 and 1e-5 behave alike; 1e-3 and more penalise the short (0.2 s) stop intervals' ZMP
  // (the term grows as T^-4), which missed walk-forward's stop by 9-15 mm and lost side-step.
  double smoothness = 1e-4;
};

OptionsSchema<SplineZmpOptions> spline_zmp_options_schema();

// Throws std::invalid_argument, naming the option, if the margin leaves no support sole to stand
// on (it must be less than half the sole's shorter side), or if centring and smoothness are both 0.
void check_spline_zmp_options(const SplineZmpOptions& options, const SoleGeometry& sole);

}  // namespace pedilab

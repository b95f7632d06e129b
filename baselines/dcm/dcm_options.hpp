#pragma once
// The knobs of the DCM planner (baselines/dcm/dcm_planner.hpp), each with why its default.

#include "core/planning/options.hpp"

namespace pedilab {

struct DcmOptions {
  // L/R intervals: the share of T over which the DCM blends from the previous VRP to the support
  // sole (the double support at the interval's start). A step from rest needs the most: at 0.2 the
  // blend's VRP leaves the support hull by 6 mm on walk-forward and start-stop, from 0.25 on every
  // shipped scenario stays inside; 0.3 leaves room (0.15 s of T = 0.5 s, as Englsberger's DS).
  double double_support_share = 0.3;
  // The share of that double support before the virtual VRP switch (Englsberger's alpha_DS): the
  // blend replaces the DCM's exponentials on both sides of it. 0.5 centres it; at 0 the DCM
  // reaches each interval's start at full speed toward the new support and the blend, reversing it,
  // takes the ZMP up to 26 mm out of the support region (side-step), at 1 up to 3 mm (side-step).
  double switch_share = 0.5;
  // The single-support VRP this far ahead of the support sole centre [m] (a heel-to-toe shift);
  // 0: the sole centre, the most margin on every side.
  double vrp_offset_x = 0.0;
  // The queue's final S interval brings the COM itself to rest on its target (one cubic VRP meets
  // x(T), x'(T) and the VRP at T), not only the DCM, behind which the COM otherwise converges (the
  // shipped stops last 0.2-0.4 s, under three time constants 1/w = 0.17 s: walk-long's plan ends
  // 10 mm short, at 6 cm/s). Off: on the robot the settle costs a VRP swing of 9.5 cm in side-step's
  // 0.4 s stop, which replanned online from the measured state left the support hull by 4.4 mm, and
  // the driven COM error was equal or larger in every shipped scenario and mode (side-step online
  // 10.1 mm against 2.6, walk-long online 3.2 against 1.9); the plans' checks are the same.
  bool final_settling = false;
};

// Keys, ranges and documentation of DcmOptions (the defaults are the struct's).
OptionsSchema<DcmOptions> dcm_options_schema();

}  // namespace pedilab

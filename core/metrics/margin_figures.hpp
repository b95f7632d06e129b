#pragma once
// The figures of a ZMP's signed margin to a support region (positive inside) over a motion, one
// type for the plan's LIPM ZMP (core/metrics/lipm_zmp_margin.hpp), the whole-body check's
// inverse-dynamics ZMP and the drive's measured ZMP; each says how its margin is taken.

namespace pedilab {

struct MarginFigures {
  double min = 0.0;                 // the least margin [m]
  double min_time = 0.0;            // when it occurs, from the motion's start [s]
  double p5 = 0.0;                  // time-weighted 5th percentile [m]
  double violation_time = 0.0;      // time with the ZMP outside [s]
  double violation_integral = 0.0;  // integral of max(0, -margin) dt [m s]
};

}  // namespace pedilab

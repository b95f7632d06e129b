#pragma once
// The options of bcr-adaptive: defaults here (each with its reason), keys, ranges and
// documentation in the schema (adaptive_options.cpp), which the registry and `pedilab list` show.

#include "core/planning/options.hpp"

namespace pedilab {

// The most candidates on each side of the command's weights, per axis (fixed-size storage): at
// most 9 x 9 pairs per interval. The pruning leaves 2 pairs scored in most intervals of the shipped
// motions; unpruned, the defaults' 5 x 5 would still stay within the time budget (20x bcr's).
inline constexpr int kMaxCandidatesEachSide = 4;

// The span's upper bound [decades]. Near and beyond 2 the accuracy end frees the ZMP ends so far
// that the forward walk's 0.2 s stops fall on the simulated robot: in the options studies every
// candidate above 2.27 decades fell there (tilt or off-sole contact, at 1.9 to 3.0 s), and one of
// the 30 between 1.6 and 2 (at 1.96).
inline constexpr double kMaxSpanDecades = 2.0;

struct AdaptiveOptions {
  // Decades the ZMP-end weights (q1, q2) are scaled down and up against the goal weights (q3, q4),
  // on each side of the command's weights. 1.5: its family keeps the step variation's outward kick
  // inside the support region (with 1 the best candidate leaves it 0.26 mm outside), and it was
  // the best of 1, 1.5 and 2 on the held-out motions (docs/results.md, "Adaptive per-step weights").
  double span_decades = 1.5;
  // Log-spaced candidates on each side of the command's weights, per axis (2 n + 1 in all). On the
  // shipped motions 1 to 3 chose the same pairs (mostly the accuracy end); 2 keeps a midpoint for
  // intervals whose end candidate is short of margin, at 5 x 5 pairs within the time budget.
  int candidates_each_side = 2;
  // [m] the predicted ZMP margin to the support region a candidate must keep before it may trade
  // margin for COM goal accuracy: half the 8-11 mm RMS by which the inverse-dynamics ZMP departs
  // from the LIPM's; the options study found the objective flat from 0 to 20 mm.
  double required_margin = 0.005;
  // Metres of weighted COM goal miss one metre of margin shortfall costs: 10 makes the margin
  // nearly a hard requirement against the few millimetres of goal cost the family trades (flat in
  // the options study from 0.1 to 100, within the goal slack).
  double tradeoff = 10.0;
  // [m] the most goal cost a candidate may add to the command's own weights' to buy margin. The
  // planner looks one interval ahead only: the goal state it gives up is the next interval's
  // initial state, and without this bound a high trade-off bought 1 mm of margin with a 48 mm
  // lateral goal miss on the forward walk, and the lateral COM diverged over the next intervals.
  double goal_slack = 0.002;
};

OptionsSchema<AdaptiveOptions> adaptive_options_schema();

}  // namespace pedilab

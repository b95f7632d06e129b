#pragma once
// The options of the mpc-herdt planner: defaults here (each with its reason), keys, ranges and
// documentation in the schema (herdt_options.cpp), which the registry and `pedilab list` show.

#include "core/planning/options.hpp"

namespace pedilab {

// Herdt et al. 2010's cost of one horizon QP, summed over its samples k = 1..N:
//   velocity/2 |C'_k - C'_ref,k|^2 + zmp/2 |Z_k - Z_feet,k|^2 + jerk/2 |u_k|^2
// (their alpha, beta, gamma), Z_feet the footsteps' centres the ZMP is kept near (herdt_qp.hpp).
struct HerdtWeights {
  double velocity = 1.0;  // alpha: the velocity reference is what the walk is asked for
  // beta. Driven on the robot (the five scenarios, playback and online, gamma 1e-6): 1 fell on the
  // step variation played back, 3 completed all ten drives, 5 fell there too, 10 tracked the walks
  // best (COM error 4.4 mm at most against 16.8) but stopped online on the step variation (IK).
  // The authors' implementation (jrl-walkgen) weighs the ZMP 1e-6 against the velocity's 1: the
  // ZMP then rides the polygons' edges.
  double zmp = 3.0;
  double jerk = 1e-6;     // gamma: Wieber 2006's ratio to the ZMP's (mpc's)
};

// The kinematic polygon: where a foot may land relative to the support foot's sole centre, in
// world axes (the feet keep their orientation), lateral distances outward from the support foot
// (to the left for a left foot). UT-mu2's: its whole-body IK, in double support with the COM at
// the walks' 0.29 m and 30 % of the way from the support foot, reaches 0.176 m ahead, 0.121 m
// behind and 0.243 m of lateral distance from the 0.094 m stance; the rectangle is the largest
// with these ends whose corners the IK reaches with 10 % to spare (tests/mpc/herdt_reach_test.cpp).
struct StepReach {
  double forward = 0.12;   // [m] ahead of the support foot
  double backward = 0.08;  // [m] behind it
  double outward = 0.18;   // [m] the largest lateral distance of the sole centres
  // [m] no crossing: the lateral distance is at least the robot's narrowest stance plus this
  // (min_stance_width: robot.yaml `narrowest_stance`, else the sole's width, soles side by side;
  // UT-mu2: 0.069 + 0.01 = 0.079 m). The IK alone lets the feet overlap.
  double clearance = 0.01;
};

struct HerdtOptions {
  // Herdt et al. 2010's horizon: 16 periods of 0.1 s, 1.6 s, two to three steps of the shipped walks.
  int horizon_steps = 16;
  double period = 0.1;  // [s] the jerk is constant over each; a T that is no multiple: as mpc's
  HerdtWeights weights;
  StepReach reach;
  // L/R steps: share of T in double support before the support sole alone (mpc's, for its reason).
  double double_support_share = 0.4;
  // [m] kept from every sole and support polygon edge at the samples (mpc's)
  double margin = 0.005;
  int max_iterations = 200;  // active-set changes per horizon QP
};

OptionsSchema<HerdtOptions> herdt_options_schema();

}  // namespace pedilab

#pragma once
// The options of the mpc planner: defaults here (each with its reason), keys, ranges and
// documentation in the schema (mpc_options.cpp), which the registry and `pedilab list` show.

#include "core/planning/options.hpp"

namespace pedilab {

// The cost of one horizon QP, summed over its samples k = 1..N (Herdt et al. 2010, eq. (14), with
// footstep-derived references):
//   jerk/2 |u_k|^2 + zmp/2 |z_k - z_ref,k|^2 + velocity/2 |v_k - v_ref,k|^2
// z_ref: the footstep reference (the support sole centre, as preview's); v_ref: the mean velocity of
// the feet's midpoint over the step containing the sample (0 for S steps).
struct MpcWeights {
  // Wieber 2006's ratio of jerk to ZMP-tracking weights (1e-6 with ZMP errors in m, as Kajita's
  // preview control): the ZMP follows its reference closely, the support polygons bind only where
  // the reference moves faster than a jerk-limited ZMP can.
  double jerk = 1e-6;
  double zmp = 1.0;
  // Herdt et al.'s velocity tracking is for footsteps the QP chooses; with the steps given it
  // fights the footstep reference: driven on the robot, 0.01 changed little, 0.1 took the side
  // step's COM 70 mm off its plan, 1 made the step variation fall (and the ZMP ride the edges).
  double velocity = 0.0;
};

struct MpcOptions {
  // Herdt et al. 2010's horizon: 16 periods of 0.1 s, 1.6 s, longer than any shipped step.
  int horizon_steps = 16;
  double period = 0.1;  // [s] the jerk is constant over each; a T that is no multiple: see mpc_planner.hpp
  MpcWeights weights;
  // L/R steps: share of T in double support (hull of both soles) before the support sole alone.
  // It must span more than one period: a ZMP that is continuous with one jerk per period moves
  // monotonically within the first one, so 0.2 (preview's) of a 0.5 s step, a single period, left
  // no way to shift the weight before single support and the forward walk's COM diverged
  // laterally at its first step. Driven on the robot (playback and online, the five scenarios),
  // 0.3 and 0.5 failed the online step variation (IK), 0.4 completed all ten drives.
  double double_support_share = 0.4;
  // [m] kept from every polygon edge at the samples: covers the ZMP's bulge between samples with
  // room to spare (mpc_planner_test measures the bulge), as a margin for the robot's real ZMP.
  double margin = 0.005;
  int max_iterations = 200;  // active-set changes per horizon QP
};

OptionsSchema<MpcOptions> mpc_options_schema();

}  // namespace pedilab

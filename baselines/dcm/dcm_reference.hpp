#pragma once
// The DCM reference of Englsberger et al. 2015 over the whole command queue, reduced to what the
// interval to plan (commands.front()) needs; both axes at once (they share every time constant).
//
// VRP waypoints (eCMP = VRP = ZMP: planar, the LIPM height constant within an interval): an L/R
// step's is its support sole centre (+ vrp_offset_x), an S interval's its COM target. The queue
// ends at rest: on the last S target, or at the midpoint of the final feet after a last step.
// Continuous double support: each L/R interval opens with a blend of share * T, and a step's VRP
// holds, virtually, from the switch inside its own blend (at switch_share of it) to the switch
// inside the next interval's blend (an S interval's blend spans its T). The DCM at those switches
// follows backwards from the queue's end, xi_k = r_k + e^{-w D_k} (xi_{k+1} - r_k) with D_k the
// time from switch to switch; an S interval ends at rest on its target whatever follows, so the
// recursion stops at the first S. The sum is unrolled forwards (nothing stored, one exp a step):
//   xi_1 = sum_k W_k (1 - f_k) r_k + W_end xi_rest,   W_1 = 1, W_{k+1} = W_k f_k, f_k = e^{-w D_k}.

#include <span>

#include <Eigen/Core>

#include "baselines/dcm/dcm_options.hpp"
#include "core/planning/settings.hpp"
#include "core/planning/state.hpp"
#include "core/planning/step_command.hpp"

namespace pedilab {

struct DcmIntervalReference {
  Eigen::Vector2d vrp = Eigen::Vector2d::Zero();  // L/R: the single-support VRP; S: the target
  double blend_duration = 0.0;                     // L/R: share * T; S: T
  // Where the blend hands over: L/R on the single-support exponential toward end_dcm; S the target.
  Eigen::Vector2d blend_end_dcm = Eigen::Vector2d::Zero();
  Eigen::Vector2d end_dcm = Eigen::Vector2d::Zero();  // the DCM at T: the end-of-step point
  bool final_stop = false;                           // an S interval, the last of the queue
};

// omega: of the interval to plan; the look-ahead intervals' follow from the COM heights their
// predecessors end at. Throws InvalidCommand for a look-ahead command whose target, T or COM
// height the reference cannot use (the front command is checked by the planner contract).
DcmIntervalReference dcm_interval_reference(const Feet& feet, std::span<const StepCommand> commands, double omega,
                                            const PlannerSettings& settings, const DcmOptions& options);

}  // namespace pedilab

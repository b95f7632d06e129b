#pragma once
// dcm: the divergent-component-of-motion planner of Englsberger, Ott & Albu-Schaeffer,
// "Three-Dimensional Bipedal Walking Control Based on Divergent Component of Motion" (T-RO 31(2),
// 2015) with the continuous double support of their IROS 2014 paper, planar: the VRP (= eCMP =
// ZMP) on level ground, the LIPM with the interval's omega, xi = x + x'/w, xi' = w (xi - r_vrp),
// x' = -w (x - xi). Closed form, per axis:
//   - the DCM reference over the whole queue (dcm_reference.hpp): VRP waypoints at the support
//     sole centres (S: the COM target, at rest), end-of-step DCMs backwards from the last one;
//   - L/R: over share * T a cubic Hermite DCM blend (dcm_blend.hpp) from the actual DCM and ZMP at
//     t = 0 to the single-support exponential, then the constant VRP to the end-of-step DCM;
//   - S: the blend to the target at rest over T (option final_settling: the queue's final S
//     brings the COM to rest there too, otherwise it converges behind the DCM);
//   - the COM: the exact LIPM response to that VRP from the exact initial state, piece by piece
//     (piece_from_state), so x'' = w^2 (x - zmp) holds exactly and the state is continuous.
// This interval's part only: the planner is called again for the next one, from the state reached.
//
// Where the ZMP starts: where the previous interval left it when the state carries the COM
// acceleration (PlannerState::com_acceleration: then the ZMP and the DCM velocity are continuous
// across the seam), otherwise under the COM (zero acceleration: the first interval, a measured
// state). A DCM that differs from the reference (a measured state, a start from rest) is absorbed
// by the blend, which meets any initial DCM and velocity and still hands over to the reference at
// its end, with the VRP on the sole centre in single support. Re-anchoring instead by moving the
// single-support VRP so that the actual DCM reaches the end-of-step point would put that VRP 46 mm
// from the sole centre, off the sole (half width 35 mm), for the first step from standing (the DCM
// there starts 44 mm from the reference), and moves it by the DCM error (x 1.06) whenever measured.
//
// Unlike the paper's planner it does not aim at the desired boundary values (23)-(26) nor use the
// weights, beta or alpha: the footsteps alone set the motion. Nothing holds the ZMP in the support
// region as a constraint; the waypoints lie at the sole centres and the blends between them
// stayed inside on every shipped scenario (tested by the walk and conformance suites).

#include "baselines/dcm/dcm_options.hpp"
#include "core/planning/planner.hpp"

namespace pedilab {

class DcmPlanner final : public PlannerWith<PlannerWorkspace> {
 public:
  // Throws OptionError (a std::invalid_argument) for options outside their schema's ranges.
  DcmPlanner(const PlannerSettings& settings, const DcmOptions& options);

  const DcmOptions& options() const { return options_; }

 protected:
  void plan_axes(const PlanRequest& request, PlannerWorkspace& workspace, IntervalPlan& out) const override;

 private:
  DcmOptions options_;
};

}  // namespace pedilab

#pragma once
// qp-box: the paper's stepwise planner with the ZMP of each axis held inside the support region
// by hard inequalities on its ends, by the active-set method of qp/box_qp.hpp. The QP is solved
// per axis, so the 2-D regions become boxes (common/support_boxes.hpp):
//   xZ0:   a box inside the hull of both soles that contains the relaxed QP's own ZMP start
//          (x_free, y_free) whenever the hull does;
//   xZT:   L/R steps the support sole (exact); S steps the like box for the relaxed QP's end;
//   entry: L/R steps the ZMP (10) at t_e = lift_deadline_share T, E xZ0 + (1 - E) xZT with
//          E = e^{-beta w t_e}, inside the support sole too;
// boxes shrunk by `margin`; and one row on the goal:
//   capture point at T, x(T) + v(T)/w (linear in xZ0, xZT): no farther from the goal's,
//          dxGT + dvT/w, than the relaxed QP's own; where the other rows exclude that, inside
//          the landed feet's support instead (a box in their hull, shrunk by `margin`), from
//          where the next interval can still hold the COM over the feet.
// A row becomes active only where the relaxed QP's ZMP leaves the support region, so qp-box equals
// the relaxed QP otherwise. Why the ZMP rows suffice: both axes share the factor e^{-beta w t}, so
// the 2-D ZMP moves on the segment from (xZ0, yZ0) toward (xZT, yZT), and a segment between points
// of a convex region stays in it (every box lies in the hull). The exponential only approaches xZT,
// so without the entry row a ZMP end on the sole's edge may never enter the sole before T and the
// foot would lift at finish_interval's fallback time with the ZMP outside; with it the ZMP enters
// both axes' ranges by t_e, lift-off is there or earlier, and from then on each axis keeps
// approaching its end inside the sole. The trajectory is the exponential piece (10)-(12).
// Why the capture-point row: the goal (xGT, vT) is soft, and D xi = s leaves two degrees of freedom
// per axis. Once a box holds one ZMP end, the other (xZT, weighted 160 times more than xZ0 by the
// paper's q1 = 16, q2 = 0.1) stays near its desired value and the goal gives way; with both ends
// held the goal is whatever the dynamics make of them. What gives way is the unstable mode: the
// capture point misses by d, the next interval starts with it and grows it by e^{wT} (18 at
// T = 0.5 s), its ZMP is held again, and the walk runs away: with the ZMP ends alone and margin
// 10 mm the forward walk ended with its COM 165 m from the goal, every interval "solved" and the
// ZMP margin 0.0 mm throughout (0.17 m at 8 mm, 710 m at 20 mm; step variation, walk-long and
// the humanoid's walk likewise). Holding the capture point to the relaxed QP's own distance from
// the goal's leaves the goal only its stable part to give up: the walks solve with goal gaps of
// millimetres, and where boxes, deadline and capture point cannot all hold (even in the landed
// support) the interval is reported infeasible, as a push the support sole cannot brake in time
// is (docs/planners.md, "The planners", for which margins each shipped scenario solves).
// Why not xZ0 in the kicking sole (its desired value (25)), nor fixed inscribed boxes: the paper's
// solutions start the ZMP between the feet or already under the support foot, and the ends are
// sensitive (the unstable mode grows e^{wT} ~ 60x): boxing xZ0 into the kicking sole made the
// forward walk diverge from the second step, and clipping it by 0.7 mm with a fixed box at the
// staggered stop made the stop diverge.

#include "core/planning/options.hpp"
#include "core/planning/planner.hpp"

namespace pedilab {

struct BoxQpOptions {
  double margin = 0.0;               // [m] kept from every sole edge
  // L/R: the ZMP must be inside the support sole by this share of T (lift-off at the latest,
  // leaving the swing the rest). Late enough for the paper's own lift-off in the scenarios (up to
  // 0.77 T in the step variation's outward step): at 0.75 T the deadline bound there by 1.6 mm and
  // the step variation diverged, at 0.5 T from its second step.
  double lift_deadline_share = 0.8;
};

// Keys, ranges and documentation of BoxQpOptions (the defaults are the struct's).
OptionsSchema<BoxQpOptions> box_qp_options_schema();

class BoxQpPlanner final : public PlannerWith<PlannerWorkspace> {
 public:
  BoxQpPlanner(const PlannerSettings& settings, const BoxQpOptions& options)
      : PlannerWith(settings), options_(options) {}

 protected:
  void plan_axes(const PlanRequest& request, PlannerWorkspace& workspace,
                 IntervalPlan& out) const override;

 private:
  BoxQpOptions options_;
};

}  // namespace pedilab

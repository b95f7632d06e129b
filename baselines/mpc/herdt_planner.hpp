#pragma once
// mpc-herdt: linear MPC of the LIPM with automatic footstep placement, after Herdt, Diedam,
// Wieber, Dimitrov, Mombaur, Diehl, "Online walking motion generation with automatic foot step
// placement" (Advanced Robotics 24(5-6), 2010), run stepwise like the paper's planner.
//
// Per interval, as mpc (mpc_planner.hpp): the cart-table state of both axes from the reached COM
// position and velocity and the carried acceleration (0 without one); every period the horizon QP
// (herdt_qp.hpp) is posed over the next N samples and solved by the dense Goldfarb-Idnani solver,
// its first jerk applied for one period as an exact LIPM piece. What differs is the QP: the landings
// of the steps in the horizon are its variables (footstep_schedule.hpp), the cost tracks a COM
// velocity reference and keeps the ZMP near the feet it chose, and each landing stays in the
// kinematic polygon of StepReach relative to the foot it steps from (landing_region). The step
// commands give the timing, which foot steps, and (unless the request carries a VelocityReference)
// the velocity: the mean velocity of the commanded feet's midpoint over each command.
// The landing of the current step is re-decided by every QP of the interval, as Herdt et al.
// re-decide it every period until touchdown; the plan's landing (out.feet_end, where the swing
// goes) is the last QP's, planned from the interval's predicted end. The current interval's own
// support (the request's feet) never depends on it, so the applied motion is consistent with any
// landing the QPs choose.
// Departures from the paper: the stepwise contract re-seeds the horizon at each interval's
// reached state and plans the current interval's periods ahead on the model; double support is
// modelled (the paper's steps switch support instantly) with a sliding sole where the hull of two
// undecided feet is not linear (footstep_schedule.hpp); the feet keep the world orientation: a
// request with a turned foot is refused (InvalidCommand "yaw_deg", traits.turns false; the paper fixes
// the orientations beforehand, so turning would rotate its polygons, not built); the kinematic polygon is a
// rectangle (the paper's is a polygon of the robot's leg), its numbers UT-mu2's.

#include <array>
#include <memory>
#include <span>
#include <vector>

#include "baselines/mpc/footstep_schedule.hpp"
#include "baselines/mpc/herdt_options.hpp"
#include "baselines/mpc/herdt_qp.hpp"
#include "core/planning/planner.hpp"

namespace pedilab {

// Sees every horizon QP the planner solves, right after its solve (tests, diagnostics).
class HerdtQpObserver {
 public:
  virtual ~HerdtQpObserver() = default;
  // `window`: the QP's N samples; `landings`: the interval's; `period`: its index in the interval.
  virtual void solved(const HerdtQp& qp, std::span<const FootstepSample> window, std::span<const Landing> landings,
                      int period, std::span<const int> warm_rows) = 0;
};

struct HerdtWorkspace final : PlannerWorkspace {
  explicit HerdtWorkspace(const HerdtOptions& options);

  HerdtQp qp;
  std::vector<FootstepSample> schedule;  // the interval's samples, t = period .. (M - 1 + N) period
  std::vector<Landing> landings;
  struct ActiveRow {
    int sample;   // index into schedule, -1 for a kinematic row
    int landing;  // index into landings for a kinematic row
    int edge;
  };
  std::vector<ActiveRow> active;  // the last QP's active rows
  std::vector<int> warm_rows;     // those rows in the next QP's layout
  HerdtQpObserver* observer = nullptr;
};

class HerdtPlanner final : public PlannerWith<HerdtWorkspace> {
 public:
  // Throws std::invalid_argument for options outside their schema's ranges or a kinematic polygon
  // the robot's sole leaves empty.
  HerdtPlanner(const PlannerSettings& settings, const HerdtOptions& options);

  const HerdtOptions& options() const { return options_; }
  // The rectangle of StepReach: ahead and behind the support foot, laterally from the sole's
  // width plus the clearance to `outward`, on the kicking foot's side.
  std::optional<SupportRegion> landing_region(StepFoot kicking, const Eigen::Vector2d& support) const override;

 protected:
  std::unique_ptr<HerdtWorkspace> create_workspace() const override;
  void plan_axes(const PlanRequest& request, HerdtWorkspace& workspace, IntervalPlan& out) const override;

 private:
  HerdtOptions options_;
  std::array<HalfPlanes, 2> reach_;  // the landing regions of a left, a right foot around the origin
};

}  // namespace pedilab

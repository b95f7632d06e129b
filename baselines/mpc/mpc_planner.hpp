#pragma once
// mpc: linear model predictive control of the LIPM in its cart-table form, Wieber 2006
// ("Trajectory free linear model predictive control for stable walking in the presence of strong
// perturbations"): ZMP tracking with the footsteps given, run stepwise like the paper's planner.
// Herdt et al. 2010's footsteps as decision variables and velocity reference are mpc-herdt's
// (herdt_planner.hpp), not this planner's.
//
// Per interval: the state of both axes X = (x, x', x'') starts from the reached COM position and
// velocity, exactly, and the acceleration the previous interval ended with (PlannerState::
// com_acceleration); without one (the first interval) from 0, the ZMP under the COM, as for a
// robot standing still. The robot driver's online mode measures position and velocity and hands
// on the previous plan's end acceleration, the controller's own state (core/driver/drive.cpp: a
// measured one would be a second difference of noisy positions). Every period the horizon QP (horizon_qp.hpp) is posed
// from the current model state over the next N samples of the footstep queue's support polygons
// (support_schedule.hpp), solved by the dense Goldfarb-Idnani solver (qp/dense_qp.hpp), and its
// first jerk of each axis is applied for one period: closed loop on the model, receding horizon.
// Each applied period is one exact LIPM piece (the COM is cubic, its ZMP x - x''/w^2 cubic too, as
// preview's), chained by AxisTrajectory::piece_from_state.
//
// - Period: an interval of length T is planned with M = max(1, round(T / period)) periods of
//   T / M, the nearest period that divides T (for T = 0.75 s and 0.1 s: 8 periods of 93.75 ms), so
//   the ZMP at T is a constraint sample of the last QP and every QP of a walk with one T and one
//   COM height shares H and its Cholesky factor. The horizon's duration scales with it.
// - Support polygons: double support for a share of each L/R step, except where no weight has to
//   move (the ZMP starts in the support sole, or the same foot supports again): the contract lifts
//   the foot at the ZMP's first entry into the support sole, so those steps are single support
//   from t = 0 (support_schedule.hpp).
// - Warm start: each QP after the first of an interval starts from the previous QP's active rows
//   moved one sample earlier (the same support polygon edge at the same instant), the row of the
//   sample that left the horizon dropped. Never across plan() calls: a plan depends on its request
//   only (the conformance suite replans with used workspaces and expects the same bits).
// - A horizon QP that is not solved (infeasible polygons, iteration limit) is reported in the
//   plan's diagnostics (the first failure's status); its last iterate is applied if finite, else
//   zero jerk, so the plan stays an exact LIPM motion for inspection, never marked solved.
// - Between samples the cubic ZMP may bulge across an edge the samples respect: registered as the
//   ZMP constraint's between_samples (measured: see the registration in baselines/register.cpp).
// Deviations from the papers: the footsteps are given (Herdt et al. choose them in the QP), the
// polygons and references come from the step commands, and the stepwise contract re-seeds the
// model at each interval's reached state.

#include <memory>
#include <span>
#include <vector>

#include "baselines/mpc/horizon_qp.hpp"
#include "baselines/mpc/mpc_options.hpp"
#include "baselines/mpc/support_schedule.hpp"
#include "core/planning/planner.hpp"

namespace pedilab {

// Sees every horizon QP the planner solves, right after its solve (tests, diagnostics).
class HorizonQpObserver {
 public:
  virtual ~HorizonQpObserver() = default;
  // `samples`: the QP's N samples (time since the interval's start); `period`: its index in the
  // interval; `warm_rows`: the rows its solve was warm-started with.
  virtual void solved(const HorizonQp& qp, std::span<const SupportSample> samples, int period,
                      std::span<const int> warm_rows) = 0;
};

struct MpcWorkspace final : PlannerWorkspace {
  explicit MpcWorkspace(const MpcOptions& options);

  HorizonQp qp;
  std::vector<SupportSample> schedule;  // the interval's samples, t = period .. (M - 1 + N) period
  struct ActiveRow {
    int sample;  // index into schedule
    int edge;
  };
  std::vector<ActiveRow> active;  // the last QP's active rows
  std::vector<int> warm_rows;     // those rows in the next QP's layout
  HorizonQpObserver* observer = nullptr;
};

class MpcPlanner final : public PlannerWith<MpcWorkspace> {
 public:
  // Throws std::invalid_argument for options outside their schema's ranges.
  MpcPlanner(const PlannerSettings& settings, const MpcOptions& options);

  const MpcOptions& options() const { return options_; }
  // M, the number of periods an interval of length T is planned with.
  static int periods_in(double T, double period);

 protected:
  std::unique_ptr<MpcWorkspace> create_workspace() const override;
  void plan_axes(const PlanRequest& request, MpcWorkspace& workspace, IntervalPlan& out) const override;

 private:
  MpcOptions options_;
};

}  // namespace pedilab

#pragma once
// preview: Kajita et al. 2003 ZMP preview control on the cart-table model, run continuously across
// the stepwise contract's intervals. "Plan one interval" maps onto the controller as: run the
// control law over [0, T] from the reached state, previewing the footstep reference of the
// commands ahead (preview/footstep_reference.hpp, through the whole queue, the last value held
// beyond it), so consecutive plans are one controller run cut at the seams.
// - State: per axis the cart-table state X = (x, x', x'') starts from the reached COM position
//   and velocity and PlannerState::com_acceleration, the acceleration the previous interval ended
//   with, so the COM acceleration and the ZMP x - x''/w^2 are continuous across every seam. Without
//   one (the first interval) x'' = 0: the ZMP under the COM, as for a robot standing still. The
//   robot driver's online mode measures position and velocity and hands on the previous plan's
//   end acceleration (core/driver/drive.cpp).
// - The law, in the incremental form of Katayama et al. 1985 that gives it its integral action
//   (preview/preview_gains.hpp): du_k = -Gi e_k - Gx (X_k - X_{k-1}) - sum_j Gp(j) (r_{k+j} -
//   r_{k+j-1}), u_k = u_{k-1} + du_k. Its memory beyond X is the last jerk u_{-1} (X_{-1} follows
//   from it: X_0 = A X_{-1} + B u_{-1}), which the contract does not carry. It is reconstructed at
//   each seam as the jerk the law itself applies there: the u_{-1} for which du_0 = 0, i.e. the
//   jerk held across the seam. Against the same law run once over the whole forward walk the
//   stepwise plan's ZMP differs by 0.85 mm at most (u_{-1} = 0 instead: 4.9 mm; preview_test).
//   Without a carried acceleration the COM moved with zero jerk before t = 0 (u_{-1} = 0: at rest,
//   for a robot standing still).
// - zc = g / w^2, the interval's starting COM height, as omega. The controller runs over T in dt
//   steps (a shorter last one if T is no multiple of dt). Each control step becomes one exact
//   LIPM piece: the cart-table COM is cubic within a step, its ZMP x - x''/w^2 is cubic too, and
//   piece_from_state reproduces the discrete state (checked, 1e-9 m).
// Gains are computed once per (dt, height) and shared by all workspaces.

#include <memory>
#include <mutex>
#include <vector>

#include "baselines/preview/preview_gains.hpp"
#include "core/planning/options.hpp"
#include "core/planning/planner.hpp"

namespace pedilab {

struct PreviewOptions {
  double dt = 0.005;                // control period [s]
  double preview_time = 1.6;        // [s]
  PreviewControlWeights weights;    // Qe = 1, R = 1e-6
  double double_support_share = 0.2;  // share of T in which the reference moves to the support sole
};

// Keys, ranges and documentation of PreviewOptions (the defaults are the struct's).
OptionsSchema<PreviewOptions> preview_options_schema();

struct PreviewWorkspace final : PlannerWorkspace {
  std::shared_ptr<const PreviewGains> gains;  // of the last height planned for
  std::array<std::vector<double>, 2> reference;
};

class PreviewPlanner final : public PlannerWith<PreviewWorkspace> {
 public:
  // Throws std::invalid_argument for dt, preview_time or weights <= 0, or a share outside (0, 1].
  PreviewPlanner(const PlannerSettings& settings, const PreviewOptions& options);

  // The gains for COM height `height` (computed on first use, then shared).
  std::shared_ptr<const PreviewGains> gains_for(double height) const;
  const PreviewOptions& options() const { return options_; }

 protected:
  void plan_axes(const PlanRequest& request, PreviewWorkspace& workspace,
                 IntervalPlan& out) const override;

 private:
  PreviewOptions options_;
  mutable std::mutex cache_mutex_;
  mutable std::vector<std::shared_ptr<const PreviewGains>> cache_;
};

}  // namespace pedilab

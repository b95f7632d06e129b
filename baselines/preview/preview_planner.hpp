#pragma once
// preview: Kajita et al. 2003 ZMP preview control on the cart-table model, run stepwise like the
// paper's planner. Per interval and axis the cart-table state starts from the reached COM position
// and velocity with the acceleration the LIPM gives for the ZMP on its reference,
// a0 = w^2 (x0 - r(0)) (the contract carries no acceleration; this starts the ZMP on its
// reference instead of under the COM), and the control law runs in its incremental form restarted
// as if the COM had moved with zero jerk before t = 0 (bumpless). The controller runs over
// T with dt steps, previewing the footstep reference (preview/footstep_reference.hpp) 1.6 s ahead
// through the command queue. zc = g / w^2, the interval's starting COM height, as omega. Each
// control step becomes one exact LIPM piece: the cart-table COM is cubic within a step, its ZMP
// x - x''/w^2 is cubic too, and piece_from_state reproduces the discrete state (checked, 1e-9 m).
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

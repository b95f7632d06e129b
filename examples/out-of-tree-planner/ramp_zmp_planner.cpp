// ramp-zmp: a two-point boundary planner. Per axis the ZMP is a ramp p(t) = a + b t, and the LIPM
// COM x'' = w^2 (x - p) is x(t) = a + b t + C1 e^{wt} + C2 e^{-wt}. The four unknowns (a, b, C1,
// C2) meet the measured initial state and the command's goal state (xGT, vT of eq. (25)-(26))
// exactly; the ZMP ends are left free, so unlike the paper's relaxation nothing keeps them near the
// support sole. A baseline for how much the paper's ZMP terms matter.
#include <cmath>

#include <Eigen/Dense>

#include <pedilab/core/planning/plugin.hpp>

namespace {

using namespace pedilab;

struct NoWorkspace final : PlannerWorkspace {};

class RampZmpPlanner final : public PlannerWith<NoWorkspace> {
 public:
  using PlannerWith::PlannerWith;

 private:
  void plan_axes(const PlanRequest&, NoWorkspace&, IntervalPlan& out) const override {
    const double w = out.omega, T = out.T, E = std::exp(w * T);
    Eigen::Matrix4d A;  // rows: x(0), v(0), x(T), v(T); columns: a, b, C1, C2
    A << 1, 0, 1, 1,  //
        0, 1, w, -w,  //
        1, T, E, 1 / E,  //
        0, 1, w * E, -w / E;
    const Eigen::PartialPivLU<Eigen::Matrix4d> lu(A);
    for (AxisPlan& axis : out.axes) {
      const IntervalProblem& p = axis.problem;
      const Eigen::Vector4d rhs(p.initial.position, p.initial.velocity, p.desired.com_end, p.desired.velocity_end);
      const Eigen::Vector4d c = lu.solve(rhs);
      axis.trajectory.reset(w, T);
      axis.trajectory.add_piece(
          AxisTrajectory::piece_from_state(w, 0.0, p.initial.position, p.initial.velocity, {c(0), c(1), 0.0, 0.0}));
      axis.planned = trajectory_boundary(axis.trajectory);
    }
    out.diagnostics = {};
    out.diagnostics.detail = "ZMP ramp meeting the goal state (closed form)";
  }
};

}  // namespace

PEDILAB_PLUGIN(registries) {
  PlannerTraits traits;  // family External: a plugin's
  traits.reference = "pedilab example plugin: ZMP ramp per interval meeting the goal COM state exactly (no ZMP terms)";
  traits.allocation_free_when_warm = true;
  registries.planners.add({"ramp-zmp", "example plugin: per-axis ZMP ramp, COM goal state met exactly", traits, {},
                           [](const PlannerSettings& settings, const OptionValues&) -> std::unique_ptr<const Planner> {
                             return std::make_unique<RampZmpPlanner>(settings);
                           }});
}

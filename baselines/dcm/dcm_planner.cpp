// dcm: the DCM plan of one interval as exact LIPM pieces (see dcm_planner.hpp).
#include "baselines/dcm/dcm_planner.hpp"

#include "baselines/dcm/dcm_blend.hpp"
#include "baselines/dcm/dcm_reference.hpp"

namespace pedilab {

DcmPlanner::DcmPlanner(const PlannerSettings& settings, const DcmOptions& options)
    : PlannerWith(settings), options_(options) {
  const OptionsSchema<DcmOptions> schema = dcm_options_schema();
  schema.descriptors().resolve(schema.values_of(options));  // throws OptionError naming the option
}

void DcmPlanner::plan_axes(const PlanRequest& request, PlannerWorkspace&, IntervalPlan& out) const {
  const DcmIntervalReference reference =
      dcm_interval_reference(request.state.feet, request.commands, out.omega, settings(), options_);
  const double w = out.omega;
  const double T = out.T;
  const bool settle = reference.final_stop && options_.final_settling;
  for (int a = 0; a < 2; ++a) {
    AxisPlan& axis = out.axes[static_cast<std::size_t>(a)];
    const double x0 = axis.problem.initial.position;
    const double v0 = axis.problem.initial.velocity;
    // Where the previous interval left the ZMP (its acceleration carried), else under the COM.
    const auto& carried = request.state.com_acceleration;
    const double start_vrp = carried ? x0 - (*carried)(a) / (w * w) : x0;
    const double vrp = reference.vrp(a);
    axis.trajectory.reset(w, T);
    if (settle) {
      axis.trajectory.add_piece(
          AxisTrajectory::piece_from_state(w, 0.0, x0, v0, settling_vrp(w, T, x0, v0, start_vrp, vrp)));
    } else {
      const double blend_end = reference.blend_duration;
      const LipmPiece blend = AxisTrajectory::piece_from_state(
          w, 0.0, x0, v0, hermite_blend_vrp(w, blend_end, x0 + v0 / w, start_vrp, reference.blend_end_dcm(a), vrp));
      axis.trajectory.add_piece(blend);
      if (blend_end < T) {  // single support on the constant VRP
        const AxisSample handover = evaluate_piece(blend, w, blend_end);
        axis.trajectory.add_piece(
            AxisTrajectory::piece_from_state(w, blend_end, handover.position, handover.velocity, {vrp, 0.0, 0.0, 0.0}));
      }
    }
    // trajectory_boundary's values; the ZMP at 0 is the first piece's c0 (no evaluation needed).
    const AxisSample end = axis.trajectory.evaluate(T);
    axis.planned = {axis.trajectory.pieces().front().zmp_poly[0], end.zmp, end.position, end.velocity};
  }
  out.diagnostics.status = SolveStatus::Solved;
  out.diagnostics.iterations = 0;
  out.diagnostics.constraint_violation = 0.0;
  out.diagnostics.detail = settle ? "DCM, final stop settled (closed form)" : "DCM (closed form)";
}

}  // namespace pedilab

#include "core/planning/planner.hpp"

#include "core/planning/com_reach.hpp"
#include "core/planning/step_targets.hpp"

#include <cmath>

#include <fmt/format.h>

namespace pedilab {

InvalidCommand::InvalidCommand(std::string key, const std::string& reason)
    : std::invalid_argument(fmt::format("{}: {}", key, reason)), key_(std::move(key)) {}

std::unique_ptr<PlannerWorkspace> Planner::make_workspace() const {
  std::unique_ptr<PlannerWorkspace> workspace = new_workspace();
  workspace->owner_ = this;
  return workspace;
}

void Planner::plan(const PlanRequest& request, PlannerWorkspace& workspace, IntervalPlan& out) const {
  if (workspace.owner_ != this) {
    throw ForeignWorkspace("Planner::plan: the workspace was made by another planner; use this planner's make_workspace()");
  }
  begin_interval(request, settings_, out);
  plan_horizontal(request, workspace, out);
  finish_interval(settings_, out);
}

void begin_interval(const PlanRequest& request, const PlannerSettings& settings, IntervalPlan& out) {
  if (request.commands.empty()) throw InvalidCommand("steps", "no command to plan");
  const StepCommand& c = request.commands.front();
  if (auto error = check_step_command(c)) throw InvalidCommand(error->key, error->reason);
  const PlannerState& s = request.state;
  if (!s.com.position.allFinite() || !s.com.velocity.allFinite()) {
    throw InvalidCommand("com", "the COM state is not finite");
  }
  if (request.zmp_start && !request.zmp_start->allFinite()) {
    throw InvalidCommand("zmp_start", "the replan's ZMP start is not finite");
  }
  if (!s.feet.left.allFinite() || !s.feet.right.allFinite()) {
    throw InvalidCommand("feet", "the foot positions are not finite");
  }
  const double height = s.com.position.z() - settings.ground_height;
  if (!(height > 0.0)) {
    throw InvalidCommand("com", fmt::format("the COM must be above the ground, height {}", height));
  }
  out.command = c;
  out.T = c.T;
  out.omega = std::sqrt(settings.gravity / height);  // (6) with zG''(0) = 0 by (9)
  out.start = s;
  out.feet_end = s.feet;
  if (c.foot != StepFoot::Stay) {
    out.feet_end.of(c.foot) = c.target;
    out.feet_end.yaw_of(c.foot) = c.yaw;
  }
  out.vertical = {s.com.position.z(), c.com_height, c.T};
  out.diagnostics = {};
  for (int a = 0; a < 2; ++a) {
    IntervalProblem& p = out.axes[static_cast<std::size_t>(a)].problem;
    p.omega = out.omega;
    p.T = c.T;
    p.beta = c.beta;
    p.initial = {s.com.position(a), s.com.velocity(a)};
    p.desired = desired_boundary(c, s, a);
    p.weights = c.weights[static_cast<std::size_t>(a)];
    if (request.zmp_start) {
      p.desired.zmp_start = (*request.zmp_start)(a);
      hold_zmp_start(request, p.weights);
    }
  }
}

void finish_interval(const PlannerSettings& settings, IntervalPlan& out) {
  const StepCommand& c = out.command;
  const bool stepping = c.foot != StepFoot::Stay;
  double lift_off = 0.0;
  bool entered = true;
  for (int a = 0; a < 2; ++a) {
    AxisPlan& axis = out.axes[static_cast<std::size_t>(a)];
    const BoundaryValues& b = axis.planned;
    if (!std::isfinite(b.zmp_start) || !std::isfinite(b.zmp_end) || !std::isfinite(b.com_end) ||
        !std::isfinite(b.velocity_end) || !axis.trajectory.coefficients_finite()) {
      throw NumericalError(fmt::format("the planned {} trajectory is not finite", a == 0 ? "x" : "y"));
    }
    axis.zmp_entry_time = -1.0;
    if (stepping) {
      const StepFoot stance = other_foot(c.foot);
      // The and the paper's rule: lift off once the ZMP has entered the support sole (for
      // the paper's monotone ZMP it then stays). A planner whose ZMP leaves the sole again shows
      // it in the support-region margin after lift-off, which the metrics report.
      if (auto entry = axis.trajectory.first_entry(sole_range_of(out.start.feet, stance, settings.sole, a))) {
        axis.zmp_entry_time = *entry;
        lift_off = std::max(lift_off, *entry);
      } else {
        entered = false;
      }
    }
  }
  if (!entered) lift_off = settings.fallback_lift_off_share * out.T;
  out.lift_off_time = stepping ? lift_off : 0.0;
  out.diagnostics.zmp_entered_support = entered;
  out.swing = {};
  if (stepping) {
    out.swing = {true, c.foot, out.start.feet.of(c.foot), out.feet_end.of(c.foot), lift_off, out.T, c.lift};
    out.swing.start_yaw = out.start.feet.yaw_of(c.foot);
    out.swing.target_yaw = out.feet_end.yaw_of(c.foot);
  }
  // Whatever the solver says, a COM beyond the leg's reach of the support is a diverged plan.
  if (out.diagnostics.status == SolveStatus::Solved) {
    if (auto excursion = com_beyond_reach(out, settings.sole, com_reach_bound(settings, out))) {
      out.diagnostics.status = SolveStatus::Diverged;
      out.diagnostics.detail = "the COM left the leg's reach of the support region";
      out.diagnostics.com_excursion = *excursion;
    }
  }
}

}  // namespace pedilab

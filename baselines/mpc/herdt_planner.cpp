// mpc-herdt: the receding-horizon loop over one interval with the footsteps in the QP (see herdt_planner.hpp).
#include "baselines/mpc/herdt_planner.hpp"

#include <algorithm>
#include <stdexcept>

#include <fmt/format.h>

#include "baselines/common/solve_outcome.hpp"
#include "baselines/mpc/mpc_planner.hpp"
#include "baselines/mpc/receding_horizon.hpp"

namespace pedilab {

namespace {

constexpr const char* kSolverName = "Goldfarb-Idnani dual active set";

// The rectangle of `reach` for a foot landing on `side` (+1 left, -1 right) of a support foot at the origin.
SupportRegion reach_rectangle(const StepReach& reach, const PlannerSettings& settings, double side,
                              const Eigen::Vector2d& support) {
  const double inner = min_stance_width(settings) + reach.clearance;
  const Eigen::Vector2d centre(0.5 * (reach.forward - reach.backward), side * 0.5 * (inner + reach.outward));
  return SupportRegion::sole(support + centre, {reach.forward + reach.backward, reach.outward - inner});
}

// A point of the plane moved into that rectangle (the nearest point of it; a point inside unchanged).
Eigen::Vector2d clamp_into(const StepReach& reach, const PlannerSettings& settings, double side,
                           const Eigen::Vector2d& support, const Eigen::Vector2d& p) {
  const double inner = min_stance_width(settings) + reach.clearance;
  const double y_low = support.y() + (side > 0.0 ? inner : -reach.outward);
  const double y_high = support.y() + (side > 0.0 ? reach.outward : -inner);
  return {std::clamp(p.x(), support.x() - reach.backward, support.x() + reach.forward),
          std::clamp(p.y(), y_low, y_high)};
}

double side_of(StepFoot foot) { return foot == StepFoot::Left ? 1.0 : -1.0; }

}  // namespace

HerdtWorkspace::HerdtWorkspace(const HerdtOptions& options) : qp(options) {
  const auto rows = static_cast<std::size_t>(SupportRegion::kMaxVertices * 3 * options.horizon_steps);
  active.reserve(rows);
  warm_rows.reserve(rows);
}

HerdtPlanner::HerdtPlanner(const PlannerSettings& settings, const HerdtOptions& options)
    : PlannerWith(settings), options_(options) {
  const HerdtWeights& w = options.weights;
  const StepReach& r = options.reach;
  if (options.horizon_steps < 2 || !(options.period > 0.0) || !(w.jerk > 0.0) || !(w.zmp >= 0.0) ||
      !(w.velocity >= 0.0) || !(options.double_support_share >= 0.0) || !(options.double_support_share <= 1.0) ||
      !(options.margin >= 0.0) || options.max_iterations < 1 || !(r.forward >= 0.0) || !(r.backward >= 0.0) ||
      !(r.clearance >= 0.0)) {
    throw std::invalid_argument(
        "mpc-herdt: horizon_steps >= 2, period > 0, weights.jerk > 0, other weights >= 0, double_support_share in "
        "[0, 1], margin >= 0, max_iterations >= 1, reach.forward, reach.backward, reach.clearance >= 0");
  }
  const double inner = min_stance_width(settings) + r.clearance;
  if (!(r.outward > inner)) {
    throw std::invalid_argument(fmt::format(
        "mpc-herdt: reach.outward = {} leaves no landing: it must exceed the robot's narrowest stance plus "
        "reach.clearance ({} m)",
        r.outward, inner));
  }
  reach_ = {HalfPlanes::of(reach_rectangle(r, settings, 1.0, Eigen::Vector2d::Zero())),
            HalfPlanes::of(reach_rectangle(r, settings, -1.0, Eigen::Vector2d::Zero()))};
}

std::optional<SupportRegion> HerdtPlanner::landing_region(StepFoot kicking, const Eigen::Vector2d& support) const {
  if (kicking == StepFoot::Stay) return std::nullopt;
  return reach_rectangle(options_.reach, settings(), side_of(kicking), support);
}

std::unique_ptr<HerdtWorkspace> HerdtPlanner::create_workspace() const {
  return std::make_unique<HerdtWorkspace>(options_);
}

void HerdtPlanner::plan_axes(const PlanRequest& request, HerdtWorkspace& ws, IntervalPlan& out) const {
  // Herdt et al. fix the feet's orientations before the QP; the landing variables here live in
  // world-aligned reach boxes, which a turned support foot would rotate: not built.
  const bool turned = request.state.feet.left_yaw != 0.0 || request.state.feet.right_yaw != 0.0 ||
                      std::any_of(request.commands.begin(), request.commands.end(),
                                  [](const StepCommand& c) { return c.foot != StepFoot::Stay && c.yaw != 0.0; });
  if (turned) throw InvalidCommand("yaw_deg", "mpc-herdt plans without foot yaw (its reach boxes are world-aligned)");
  const double w = out.omega;
  const int N = options_.horizon_steps;
  const int periods = MpcPlanner::periods_in(out.T, options_.period);
  const double period = out.T / periods;
  ws.qp.set_model(period, w);
  Eigen::Matrix<double, 3, 2> X = initial_cart_table_state(request);
  const Eigen::Vector2d start_zmp = (X.row(0) - X.row(2) / (w * w)).transpose();
  const bool lifts_at_start = starts_in_support_sole(out, start_zmp, settings().sole);
  sample_footstep_schedule(request.state.feet, request.commands, settings().sole, period, periods - 1 + N,
                           options_.double_support_share, lifts_at_start, start_zmp, request.velocity, ws.schedule,
                           ws.landings);
  for (AxisPlan& axis : out.axes) axis.trajectory.reset(w, out.T);
  PlanDiagnostics& diagnostics = out.diagnostics;
  ws.active.clear();
  double mismatch = 0.0;
  bool last_finite = false;
  for (int j = 0; j < periods; ++j) {
    const std::span<const FootstepSample> window(ws.schedule.data() + j, static_cast<std::size_t>(N));
    const bool factorised = ws.qp.pose(X, window, ws.landings, reach_);
    // The previous QP's active rows where this one has them: a sample's edge one sample earlier
    // (that of sample j - 1 has left), a landing's edge if it is still a variable.
    ws.warm_rows.clear();
    for (const HerdtWorkspace::ActiveRow& r : ws.active) {
      if (r.sample >= 0) {
        const int k = r.sample - j;
        if (k >= 0 && r.edge < window[static_cast<std::size_t>(k)].polygon.count +
                                   window[static_cast<std::size_t>(k)].entry_guard.count) {
          ws.warm_rows.push_back(ws.qp.first_row_of_sample(k) + r.edge);
        }
      } else if (const int v = ws.qp.variable_of(r.landing); v >= 0) {
        ws.warm_rows.push_back(ws.qp.first_row_of_variable(v) + r.edge);
      }
    }
    const SolveStatus reported = factorised ? ws.qp.solve(ws.warm_rows) : SolveStatus::NumericalFailure;
    if (ws.observer) ws.observer->solved(ws.qp, window, ws.landings, j, ws.warm_rows);
    const DenseQpSolver& solver = ws.qp.solver();
    const bool finite = factorised && solver.solution().allFinite();
    const SolveStatus status = classify_outcome(reported, finite, solver.violation(), kSupportConstraintTolerance);
    diagnostics.merge({.status = status,
                       .iterations = factorised ? solver.iterations() : 0,
                       .constraint_violation = finite ? solver.violation() : 0.0,
                       .detail = status == SolveStatus::Solved ? kSolverName : to_string(status)});
    ws.active.clear();
    if (factorised) {
      for (const int row : solver.active_inequalities()) {
        const int v = ws.qp.row_variable(row);
        if (v >= 0) {
          ws.active.push_back({-1, ws.qp.landing_of(v), ws.qp.row_edge(row)});
        } else {
          ws.active.push_back({j + ws.qp.row_sample(row), -1, ws.qp.row_edge(row)});
        }
      }
    }
    const Eigen::Vector2d jerk = finite ? ws.qp.first_jerk() : Eigen::Vector2d::Zero();
    X = apply_period_jerk(ws.qp.prediction(), w, j, period, X, jerk, out, mismatch);
    last_finite = finite;
  }
  for (AxisPlan& axis : out.axes) axis.planned = trajectory_boundary(axis.trajectory);
  if (!(mismatch <= 1e-9) && diagnostics.status == SolveStatus::Solved) {
    diagnostics.status = SolveStatus::NumericalFailure;
    diagnostics.detail = "the LIPM pieces left the cart-table state";
  }
  // The step lands where the last QP put it (landings[0] is the current command's if it steps). A
  // landing no sample weighs (the foot steps again before it bears weight, as in the step
  // variation) is not the QP's to decide: the command's target, clamped into the polygon.
  const StepFoot kicking = out.command.foot;
  if (kicking == StepFoot::Stay) return;
  Eigen::Vector3d& landing = out.feet_end.of(kicking);
  const int v = !ws.landings.empty() && ws.landings.front().command == 0 ? ws.qp.variable_of(0) : -1;
  if (v >= 0 && last_finite) {
    landing.head<2>() = ws.qp.footstep(v);
  } else {
    landing.head<2>() = clamp_into(options_.reach, settings(), side_of(kicking),
                                   out.start.feet.of(other_foot(kicking)).head<2>(), landing.head<2>());
  }
}

}  // namespace pedilab

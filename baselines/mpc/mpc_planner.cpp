// mpc: the receding-horizon loop over one interval (see mpc_planner.hpp).
#include "baselines/mpc/mpc_planner.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "baselines/common/solve_outcome.hpp"
#include "baselines/mpc/receding_horizon.hpp"

namespace pedilab {

MpcWorkspace::MpcWorkspace(const MpcOptions& options) : qp(options) {
  const auto rows = static_cast<std::size_t>(SupportRegion::kMaxVertices * options.horizon_steps);
  active.reserve(rows);
  warm_rows.reserve(rows);
}

MpcPlanner::MpcPlanner(const PlannerSettings& settings, const MpcOptions& options)
    : PlannerWith(settings), options_(options) {
  const MpcWeights& w = options.weights;
  if (options.horizon_steps < 1 || !(options.period > 0.0) || !(w.jerk > 0.0) || !(w.zmp >= 0.0) ||
      !(w.velocity >= 0.0) || !(options.double_support_share >= 0.0) || !(options.double_support_share <= 1.0) ||
      !(options.margin >= 0.0) || options.max_iterations < 1) {
    throw std::invalid_argument(
        "mpc: horizon_steps >= 1, period > 0, weights.jerk > 0, other weights >= 0, double_support_share in "
        "[0, 1], margin >= 0, max_iterations >= 1");
  }
}

namespace {

constexpr const char* kSolverName = "Goldfarb-Idnani dual active set";

}  // namespace

int MpcPlanner::periods_in(double T, double period) {
  return std::max(1, static_cast<int>(std::lround(T / period)));
}

std::unique_ptr<MpcWorkspace> MpcPlanner::create_workspace() const { return std::make_unique<MpcWorkspace>(options_); }

void MpcPlanner::plan_axes(const PlanRequest& request, MpcWorkspace& ws, IntervalPlan& out) const {
  const double w = out.omega;
  const double w2 = w * w;
  const int N = options_.horizon_steps;
  const int periods = periods_in(out.T, options_.period);
  const double period = out.T / periods;
  ws.qp.set_model(period, w);  // a failure shows in every solve's status
  Eigen::Matrix<double, 3, 2> X = initial_cart_table_state(request);
  const bool lifts_at_start = starts_in_support_sole(out, (X.row(0) - X.row(2) / w2).transpose(), settings().sole);
  sample_support_schedule(request.state.feet, request.commands, settings().sole, period, periods - 1 + N,
                          options_.double_support_share, lifts_at_start, ws.schedule);
  for (AxisPlan& axis : out.axes) axis.trajectory.reset(w, out.T);
  PlanDiagnostics& diagnostics = out.diagnostics;
  ws.active.clear();
  double mismatch = 0.0;
  for (int j = 0; j < periods; ++j) {
    const std::span<const SupportSample> window(ws.schedule.data() + j, static_cast<std::size_t>(N));
    ws.qp.pose(X, window);
    // The previous QP's active rows, one sample earlier (that of sample j - 1 has left).
    ws.warm_rows.clear();
    for (const MpcWorkspace::ActiveRow& r : ws.active) {
      const int k = r.sample - j;
      if (k >= 0 && r.edge < window[static_cast<std::size_t>(k)].polygon.count) {
        ws.warm_rows.push_back(ws.qp.first_row(k) + r.edge);
      }
    }
    const SolveStatus reported = ws.qp.solve(ws.warm_rows);
    if (ws.observer) ws.observer->solved(ws.qp, window, j, ws.warm_rows);
    const DenseQpSolver& solver = ws.qp.solver();
    const bool finite = solver.solution().allFinite();
    const SolveStatus status = classify_outcome(reported, finite, solver.violation(), kSupportConstraintTolerance);
    diagnostics.merge({.status = status,
                       .iterations = solver.iterations(),
                       .constraint_violation = finite ? solver.violation() : 0.0,
                       .detail = status == SolveStatus::Solved ? kSolverName : to_string(status)});
    ws.active.clear();
    for (const int row : solver.active_inequalities()) {
      ws.active.push_back({j + ws.qp.row_sample(row), ws.qp.row_edge(row)});
    }

    const Eigen::Vector2d jerk = finite ? ws.qp.first_jerk() : Eigen::Vector2d::Zero();
    X = apply_period_jerk(ws.qp.prediction(), w, j, period, X, jerk, out, mismatch);
  }
  for (AxisPlan& axis : out.axes) axis.planned = trajectory_boundary(axis.trajectory);
  // The pieces are the discrete cart-table motion evaluated exactly; a mismatch means breakdown.
  if (!(mismatch <= 1e-9) && diagnostics.status == SolveStatus::Solved) {
    diagnostics.status = SolveStatus::NumericalFailure;
    diagnostics.detail = "the LIPM pieces left the cart-table state";
  }
}

}  // namespace pedilab

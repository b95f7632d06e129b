// preview: the cart-table preview controller run over one interval (see preview_planner.hpp).
#include "baselines/preview/preview_planner.hpp"

#include <algorithm>
#include <cmath>
#include <optional>
#include <stdexcept>

#include <Eigen/Core>

#include "baselines/preview/footstep_reference.hpp"

namespace pedilab {

OptionsSchema<PreviewOptions> preview_options_schema() {
  OptionsSchema<PreviewOptions> s;
  s.real("dt", &PreviewOptions::dt, {.lower = 1e-4, .upper = 0.05, .unit = "s", .doc = "control period"});
  s.real("preview_time", &PreviewOptions::preview_time, {.lower = 0.1, .upper = 5.0, .unit = "s", .doc = "preview horizon"});
  s.real("weights.qe", [](PreviewOptions& o) -> double& { return o.weights.error; },
         {.lower = 0.0, .upper = 1e6, .lower_open = true, .doc = "Qe, weight of the ZMP tracking error", .log_scale = true});
  s.real("weights.r", [](PreviewOptions& o) -> double& { return o.weights.input; },
         {.lower = 0.0, .upper = 1e3, .lower_open = true, .doc = "R, weight of the jerk increment", .log_scale = true});
  s.real("double_support_share", &PreviewOptions::double_support_share,
         {.lower = 0.0, .upper = 1.0, .lower_open = true, .doc = "share of T in which the reference ZMP moves to the support sole"});
  return s;
}

namespace {

constexpr std::size_t kCachedHeights = 8;

// Gains are a smooth function of zc: a relative difference of 1e-9 (reached COM heights carry
// rounding) changes them far below the DARE's own accuracy.
bool same_height(double a, double b) { return std::abs(a - b) <= 1e-9 * std::max(a, b); }

}  // namespace

PreviewPlanner::PreviewPlanner(const PlannerSettings& settings, const PreviewOptions& options)
    : PlannerWith(settings), options_(options) {
  if (!(options.dt > 0.0) || !(options.preview_time >= options.dt) || !(options.weights.error > 0.0) ||
      !(options.weights.input > 0.0) || !(options.double_support_share > 0.0) ||
      !(options.double_support_share <= 1.0)) {
    throw std::invalid_argument("preview: dt, preview time and weights must be > 0, share in (0, 1]");
  }
}

std::shared_ptr<const PreviewGains> PreviewPlanner::gains_for(double height) const {
  const std::lock_guard<std::mutex> lock(cache_mutex_);
  for (const auto& g : cache_) {
    if (same_height(g->height, height)) return g;
  }
  auto g = std::make_shared<const PreviewGains>(compute_preview_gains(
      options_.dt, height, settings().gravity, options_.preview_time, options_.weights));
  if (cache_.size() == kCachedHeights) cache_.erase(cache_.begin());  // oldest first
  cache_.push_back(g);
  return g;
}

void PreviewPlanner::plan_axes(const PlanRequest& request, PreviewWorkspace& ws,
                               IntervalPlan& out) const {
  const double w = out.omega;
  const double w2 = w * w;
  const double height = settings().gravity / w2;
  if (!ws.gains || !same_height(ws.gains->height, height)) ws.gains = gains_for(height);
  const PreviewGains& g = *ws.gains;
  const double dt = options_.dt;
  const int full_steps = static_cast<int>(std::floor(out.T / dt + 1e-9));
  const double remainder = out.T - full_steps * dt;
  const bool partial = remainder > 1e-9;
  const int steps = full_steps + (partial ? 1 : 0);
  const int horizon = static_cast<int>(g.Gp.size());
  sample_footstep_reference(request.state.feet, request.commands, dt, options_.double_support_share,
                            steps + horizon + 1, ws.reference);
  Eigen::Matrix3d A_last, A_back;
  Eigen::Vector3d B_last, B_back;
  cart_table_step(remainder, A_last, B_last);
  cart_table_step(-dt, A_back, B_back);  // A^-1 of the triple integrator
  const Eigen::Map<const Eigen::VectorXd> preview_gain(g.Gp.data(), horizon);

  // The law's response to the state at t = 0, for the jerk reconstruction (du_0 = 0): du_0 is
  // affine in u_{-1} with slope -Gx A^-1 B.
  const Eigen::Vector3d back_input = A_back * g.B;
  const double jerk_slope = g.Gx.dot(back_input);
  const std::optional<Eigen::Vector2d>& carried = request.state.com_acceleration;

  double mismatch = 0.0;
  for (int a = 0; a < 2; ++a) {
    AxisPlan& axis = out.axes[static_cast<std::size_t>(a)];
    const std::vector<double>& r = ws.reference[static_cast<std::size_t>(a)];
    const auto preview_step = [&](int k) {
      const auto ahead = Eigen::Map<const Eigen::VectorXd>(r.data() + k + 1, horizon);
      const auto before = Eigen::Map<const Eigen::VectorXd>(r.data() + k, horizon);
      return preview_gain.dot(ahead - before);
    };
    const Eigen::Vector3d X0(axis.problem.initial.position, axis.problem.initial.velocity,
                             carried ? (*carried)(a) : 0.0);
    // The last jerk before t = 0 (see the header): held across the seam, or 0 for a state at rest.
    double u = 0.0;
    if (carried) {
      u = (-g.Gi * (g.C.dot(X0) - r[0]) - g.Gx.dot(X0 - A_back * X0) - preview_step(0)) / jerk_slope;
    }
    Eigen::Vector3d X = X0;
    Eigen::Vector3d previous = A_back * X - back_input * u;  // X_{-1} = A^-1 (X_0 - B u_{-1})
    axis.trajectory.reset(w, out.T);
    for (int k = 0; k < steps; ++k) {
      u += -g.Gi * (g.C.dot(X) - r[static_cast<std::size_t>(k)]) - g.Gx.dot(X - previous) - preview_step(k);
      // Cart-table COM within the step: x + v tau + a tau^2/2 + u tau^3/6; its ZMP x - x''/w^2.
      const std::array<double, 4> zmp{X(0) - X(2) / w2, X(1) - u / w2, 0.5 * X(2), u / 6.0};
      const LipmPiece piece = AxisTrajectory::piece_from_state(w, k * dt, X(0), X(1), zmp);
      axis.trajectory.add_piece(piece);
      const bool last_partial = partial && k + 1 == steps;
      previous = X;
      X = last_partial ? Eigen::Vector3d(A_last * X + B_last * u) : Eigen::Vector3d(g.A * X + g.B * u);
      const AxisSample end = evaluate_piece(piece, w, last_partial ? remainder : dt);
      const double gap = std::max(std::abs(end.position - X(0)), std::abs(end.velocity - X(1)) / w);
      if (!(gap <= mismatch)) mismatch = gap;  // a NaN sticks
    }
    axis.planned = trajectory_boundary(axis.trajectory);
  }
  // The pieces are the discrete cart-table motion evaluated exactly; a mismatch means breakdown.
  out.diagnostics.status = mismatch <= 1e-9 ? SolveStatus::Solved : SolveStatus::NumericalFailure;
  out.diagnostics.iterations = steps;
  out.diagnostics.constraint_violation = 0.0;
  out.diagnostics.detail = "preview control (Kajita 2003)";
}

}  // namespace pedilab

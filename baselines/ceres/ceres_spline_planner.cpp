// nls-ceres: the spline-ZMP problem with Ceres (see ceres_spline_planner.hpp).
// What Ceres allocates: the problem and its two residual blocks once per workspace; a subset
// manifold whenever the set of held knots changes; every Solve() its reduced program, evaluator
// and dense QR workspace (inside Ceres, not avoidable through its API).
#include "baselines/ceres/ceres_spline_planner.hpp"

#include <algorithm>
#include <cmath>
#include <vector>

#include <ceres/manifold.h>
#include <ceres/problem.h>
#include <ceres/sized_cost_function.h>

#include "baselines/ceres/ceres_status.hpp"
#include "baselines/common/solve_outcome.hpp"

namespace pedilab {

namespace {

// Largest |gradient| that still counts as stationary (cost per metre; the cost is ~1e-5..1e-2).
constexpr double kStationaryGradient = 1e-9;

class AxisResidualCost final : public ceres::SizedCostFunction<kAxisResiduals, kSplineKnots> {
 public:
  explicit AxisResidualCost(const AxisResiduals& residuals) : residuals_(residuals) {}

  bool Evaluate(double const* const* parameters, double* residuals,
                double** jacobians) const override {
    Eigen::Matrix<double, kAxisResiduals, 1>::Map(residuals) =
        residuals_.jacobian * KnotValues::Map(parameters[0]) + residuals_.offset;
    if (jacobians != nullptr && jacobians[0] != nullptr) {
      Eigen::Matrix<double, kAxisResiduals, kSplineKnots, Eigen::RowMajor>::Map(jacobians[0]) =
          residuals_.jacobian;
    }
    return true;
  }

 private:
  const AxisResiduals& residuals_;
};

ceres::Problem::Options borrowed_objects() {
  ceres::Problem::Options options;
  options.cost_function_ownership = ceres::DO_NOT_TAKE_OWNERSHIP;
  options.manifold_ownership = ceres::DO_NOT_TAKE_OWNERSHIP;
  return options;
}

// The gradient component a knot may still use: zero where it presses against its bound (KKT).
double free_gradient(double value, double gradient, double lower, double upper) {
  if (value <= lower && gradient > 0.0) return 0.0;
  if (value >= upper && gradient < 0.0) return 0.0;
  return gradient;
}

}  // namespace

struct CeresSplineWorkspace::Session {
  explicit Session(const SolverSettings& settings)
      : options(ceres_options(settings)),
        x_cost(problem.axes[0]),
        y_cost(problem.axes[1]),
        solver_problem(borrowed_objects()) {
    solver_problem.AddResidualBlock(&x_cost, nullptr, block(0));
    solver_problem.AddResidualBlock(&y_cost, nullptr, block(1));
    held.reserve(kSplineKnots);
  }
  double* block(int axis) { return knots.data() + axis * kSplineKnots; }

  // Holds the knots flagged in `hold` of one axis constant, frees the others.
  void apply_holds(int axis) {
    held.clear();
    for (int k = 0; k < kSplineKnots; ++k) {
      if (hold[static_cast<std::size_t>(axis * kSplineKnots + k)]) held.push_back(k);
    }
    double* values = block(axis);
    solver_problem.SetManifold(values, nullptr);
    if (held.size() == static_cast<std::size_t>(kSplineKnots)) {
      solver_problem.SetParameterBlockConstant(values);
      return;
    }
    solver_problem.SetParameterBlockVariable(values);
    auto& manifold = manifolds[static_cast<std::size_t>(axis)];
    manifold = held.empty() ? nullptr : std::make_unique<ceres::SubsetManifold>(kSplineKnots, held);
    solver_problem.SetManifold(values, manifold.get());
  }

  SplineZmpProblem problem;
  ceres::Solver::Options options;
  AxisResidualCost x_cost;  // declared before the ceres::Problem that borrows them
  AxisResidualCost y_cost;
  std::array<std::unique_ptr<ceres::SubsetManifold>, 2> manifolds;
  std::array<bool, kSplineVariables> hold{};
  std::vector<int> held;
  SplineVariables knots = SplineVariables::Zero();
  ceres::Problem solver_problem;
};

CeresSplineWorkspace::CeresSplineWorkspace() = default;
CeresSplineWorkspace::~CeresSplineWorkspace() = default;

std::unique_ptr<CeresSplineWorkspace> CeresSplinePlanner::create_workspace() const {
  auto workspace = std::make_unique<CeresSplineWorkspace>();
  workspace->session = std::make_unique<CeresSplineWorkspace::Session>(settings().solver);
  return workspace;
}

void CeresSplinePlanner::plan_axes(const PlanRequest&, CeresSplineWorkspace& workspace,
                                   IntervalPlan& out) const {
  CeresSplineWorkspace::Session& ws = *workspace.session;
  SplineZmpProblem& problem = ws.problem;
  pose_spline_problem(out, settings().sole, options_, problem);
  // Ceres' own bound handling stalls where its step presses against active bounds: it judges the
  // projected step by the model decrease of the unprojected one and declared CONVERGENCE at
  // non-stationary points (projected gradient 2e-3 measured). So the bounds are handled by a primal
  // active set (Nocedal & Wright, Alg. 16.3) and Ceres solves each working-set subproblem, the
  // least squares over the free knots with the held ones fixed on their bounds (subset manifold).
  SplineVariables x = problem.initial_guess.cwiseMax(problem.lower).cwiseMin(problem.upper);
  ws.hold.fill(false);
  for (int i = 0; i < kSplineVariables; ++i) {
    ws.hold[static_cast<std::size_t>(i)] = x(i) == problem.lower(i) || x(i) == problem.upper(i);
  }
  ceres::Solver::Summary summary;
  int iterations = 0;
  bool optimal = false;
  SplineVariables gradient;
  const int max_rounds = 4 * kSplineVariables;
  for (int round = 0; round < max_rounds && !optimal; ++round) {
    for (int a = 0; a < 2; ++a) ws.apply_holds(a);
    ws.knots = x;
    ceres::Solve(ws.options, &ws.solver_problem, &summary);
    iterations += summary.num_successful_steps + summary.num_unsuccessful_steps;
    if (summary.termination_type != ceres::CONVERGENCE) break;
    const SplineVariables step = ws.knots - x;
    // Longest step toward the subproblem's minimiser that keeps every bound; the knot blocking it.
    double alpha = 1.0;
    int blocking = -1;
    for (int i = 0; i < kSplineVariables; ++i) {
      if (ws.hold[static_cast<std::size_t>(i)] || step(i) == 0.0) continue;
      const double limit = step(i) < 0.0 ? problem.lower(i) : problem.upper(i);
      const double reach = std::max(0.0, (limit - x(i)) / step(i));
      if (reach < alpha) {
        alpha = reach;
        blocking = i;
      }
    }
    if (blocking >= 0) {
      x += alpha * step;
      x(blocking) = step(blocking) < 0.0 ? problem.lower(blocking) : problem.upper(blocking);
      ws.hold[static_cast<std::size_t>(blocking)] = true;
      continue;
    }
    x = ws.knots;
    // At the subproblem's minimiser: optimal unless a held knot is pulled inward (its multiplier,
    // the gradient signed toward the bound's outside, is negative).
    problem.gradient(x, gradient);
    int release = -1;
    double most_negative = -kStationaryGradient;
    for (int i = 0; i < kSplineVariables; ++i) {
      if (!ws.hold[static_cast<std::size_t>(i)]) continue;
      const double multiplier = x(i) == problem.lower(i) ? gradient(i) : -gradient(i);
      if (multiplier < most_negative) {
        most_negative = multiplier;
        release = i;
      }
    }
    if (release < 0) {
      optimal = true;
    } else {
      ws.hold[static_cast<std::size_t>(release)] = false;
    }
  }
  ws.knots = x;
  problem.gradient(ws.knots, gradient);
  double stationarity = 0.0;
  for (int i = 0; i < kSplineVariables; ++i) {
    stationarity = std::max(stationarity, std::abs(free_gradient(ws.knots(i), gradient(i),
                                                                 problem.lower(i), problem.upper(i))));
  }
  SolveStatus reported = to_solve_status(summary.termination_type);
  if (reported == SolveStatus::Solved && !(optimal && stationarity <= kStationaryGradient)) {
    reported = SolveStatus::IterationLimit;  // the active set did not settle at a KKT point
  }
  write_spline_trajectories(problem, ws.knots, out);
  const double violation = problem.bound_violation(ws.knots);
  out.diagnostics.status = classify_outcome(reported, ws.knots.allFinite(), violation,
                                            kSupportConstraintTolerance);
  out.diagnostics.iterations = iterations;
  out.diagnostics.constraint_violation = violation;
  out.diagnostics.detail = reported == to_solve_status(summary.termination_type)
                               ? ceres::TerminationTypeToString(summary.termination_type)
                               : "active set unsettled";
}

}  // namespace pedilab

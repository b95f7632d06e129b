// nls-ceres: the spline-ZMP problem of spline/spline_zmp_problem.hpp, the same constrained problem
// nlp-ipopt solves (the support rows at the same 33 samples), by Ceres inside an augmented
// Lagrangian, since Ceres has no general inequalities (Powell-Hestenes-Rockafellar; Nocedal &
// Wright, Sec. 17.4). Round k minimises over the knots p
//   phi(p) = 1/2 |J p + r0|^2 + rho/2 sum_i max(0, a_i p - b_i + mu_i / rho)^2,
// then mu_i <- max(0, mu_i + rho (a_i p - b_i)), and rho grows tenfold whenever the largest
// violation has not fallen to a quarter.
// phi is convex and C1 but its Hessian jumps where a row's max() switches: Ceres' Levenberg-
// Marquardt on those residuals rejected 40 % of its steps and ran out of 200 iterations on the
// first round of every walk-long interval (measured; with nonmonotonic steps, on some intervals
// of each shipped scenario for every first penalty tried). So the switches are taken outside
// Ceres, by a semismooth Newton method: with the rows whose max() is positive held as ordinary
// residuals, Ceres solves the smooth least squares (two parameter blocks, the x and y knots; one
// residual block per axis with the goal, smoothness and centring residuals, one over both with the
// held rows; exact Jacobians); a backtracking (Armijo) line search on phi accepts the step; the
// round ends when the held rows are those of the minimiser, which then minimises phi exactly.
// Convergence: the largest row violation at most kAugmentedLagrangianTolerance (1e-9 m, a hundredth
// of the tolerance classify_outcome applies) after an exactly minimised round: the knots then
// satisfy the KKT conditions of the constrained problem with the updated multipliers to Ceres'
// gradient tolerance. Status: Solved only then (and only if classify_outcome agrees); Ceres' own
// failure as it reports it (NO_CONVERGENCE -> IterationLimit); IterationLimit if the Newton steps
// or the rounds run out.
// What Ceres allocates: the problem and its three residual blocks once per workspace; every
// Solve() its reduced program, evaluator and dense QR workspace (inside Ceres, not avoidable
// through its API).

#include <algorithm>
#include <cmath>
#include <limits>

#include <ceres/problem.h>
#include <ceres/sized_cost_function.h>

#include "baselines/ceres/ceres_status.hpp"
#include "baselines/common/backend_registration.hpp"
#include "baselines/register.hpp"

namespace pedilab {

namespace {

constexpr double kAugmentedLagrangianTolerance = 1e-9;  // [m]
constexpr int kAugmentedLagrangianRounds = 30;
constexpr int kNewtonStepsPerRound = 50;

// The first penalty relative to the cost's largest curvature, its growth factor and its largest
// value (beyond it the least squares would lose the goal terms to rounding).
constexpr double kFirstPenalty = 1e2;
constexpr double kPenaltyGrowth = 10.0;
constexpr double kLargestPenalty = 1e8;
// Armijo's sufficient-decrease share and the shortest step the line search tries.
constexpr double kSufficientDecrease = 1e-4;
constexpr double kShortestStep = 1e-10;

using RowVector = Eigen::Matrix<double, kMaxSupportRows, 1>;
using RowJacobian = Eigen::Matrix<double, kMaxSupportRows, kSplineKnots, Eigen::RowMajor>;

// The multipliers, the penalty and the rows held as residuals in the current Newton step.
struct PenaltyState {
  RowVector multipliers = RowVector::Zero();
  double penalty = 1.0;
  std::array<bool, kMaxSupportRows> held{};

  // a_i p - b_i + mu_i / rho: the row's max() is active where this is positive.
  double shifted(const SplineZmpProblem& problem, const SplineVariables& p, int i) const {
    return problem.support_matrix.row(i).dot(p) - problem.support_bound(i) + multipliers(i) / penalty;
  }
  // Holds the rows whose max() is positive at p.
  void hold_active_rows(const SplineZmpProblem& problem, const SplineVariables& p) {
    for (int i = 0; i < problem.support_rows; ++i) held[static_cast<std::size_t>(i)] = shifted(problem, p, i) > 0.0;
  }
  bool holds_the_active_rows(const SplineZmpProblem& problem, const SplineVariables& p) const {
    for (int i = 0; i < problem.support_rows; ++i) {
      if ((shifted(problem, p, i) > 0.0) != held[static_cast<std::size_t>(i)]) return false;
    }
    return true;
  }
  // phi(p), the augmented Lagrangian up to a constant, and its gradient.
  double merit(const SplineZmpProblem& problem, const SplineVariables& p) const {
    double value = problem.cost(p);
    for (int i = 0; i < problem.support_rows; ++i) {
      const double s = std::max(0.0, shifted(problem, p, i));
      value += 0.5 * penalty * s * s;
    }
    return value;
  }
  void merit_gradient(const SplineZmpProblem& problem, const SplineVariables& p, SplineVariables& g) const {
    problem.gradient(p, g);
    for (int i = 0; i < problem.support_rows; ++i) {
      const double s = std::max(0.0, shifted(problem, p, i));
      if (s > 0.0) g += penalty * s * problem.support_matrix.row(i).transpose();
    }
  }
};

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

// The held rows' penalty as linear residuals sqrt(rho) (a_i p - b_i + mu_i / rho); the other rows
// (and those beyond the problem's count) are zero.
class HeldRowsCost final : public ceres::SizedCostFunction<kMaxSupportRows, kSplineKnots, kSplineKnots> {
 public:
  HeldRowsCost(const SplineZmpProblem& problem, const PenaltyState& state) : problem_(problem), state_(state) {}

  bool Evaluate(double const* const* parameters, double* residuals, double** jacobians) const override {
    SplineVariables p;
    p << KnotValues::Map(parameters[0]), KnotValues::Map(parameters[1]);
    const double root = std::sqrt(state_.penalty);
    auto r = RowVector::Map(residuals);
    r.setZero();
    const bool want_x = jacobians != nullptr && jacobians[0] != nullptr;
    const bool want_y = jacobians != nullptr && jacobians[1] != nullptr;
    if (want_x) RowJacobian::Map(jacobians[0]).setZero();
    if (want_y) RowJacobian::Map(jacobians[1]).setZero();
    for (int i = 0; i < problem_.support_rows; ++i) {
      if (!state_.held[static_cast<std::size_t>(i)]) continue;
      r(i) = root * state_.shifted(problem_, p, i);
      const auto row = problem_.support_matrix.row(i);
      if (want_x) RowJacobian::Map(jacobians[0]).row(i) = root * row.head<kSplineKnots>();
      if (want_y) RowJacobian::Map(jacobians[1]).row(i) = root * row.tail<kSplineKnots>();
    }
    return true;
  }

 private:
  const SplineZmpProblem& problem_;
  const PenaltyState& state_;
};

// Ceres' problem and the data its residual blocks read.
struct CeresSplineSession {
  CeresSplineSession(const SolverSettings& settings, const SplineZmpProblem& posed)
      : problem(posed),
        options(ceres_options(settings)),
        x_cost(problem.axes[0]),
        y_cost(problem.axes[1]),
        rows_cost(problem, state),
        solver_problem(borrowing_problem_options()) {
    solver_problem.AddResidualBlock(&x_cost, nullptr, block(0));
    solver_problem.AddResidualBlock(&y_cost, nullptr, block(1));
    solver_problem.AddResidualBlock(&rows_cost, nullptr, block(0), block(1));
  }
  CeresSplineSession(const CeresSplineSession&) = delete;  // Ceres holds pointers into it
  CeresSplineSession& operator=(const CeresSplineSession&) = delete;
  double* block(int axis) { return knots.data() + axis * kSplineKnots; }

  const SplineZmpProblem& problem;
  PenaltyState state;
  ceres::Solver::Options options;
  AxisResidualCost x_cost;  // declared before the ceres::Problem that borrows them
  AxisResidualCost y_cost;
  HeldRowsCost rows_cost;
  SplineVariables knots = SplineVariables::Zero();  // Ceres' parameter blocks
  ceres::Problem solver_problem;
};

struct RoundResult {
  SolveStatus status = SolveStatus::Solved;  // Solved: phi minimised exactly
  const char* detail = "";
};

// Minimises phi for the state's multipliers and penalty from ws.knots (semismooth Newton, see the
// top of this file); counts Ceres' steps into `iterations`.
RoundResult minimise_augmented_lagrangian(CeresSplineSession& ws, int& iterations) {
  const SplineZmpProblem& problem = ws.problem;
  PenaltyState& state = ws.state;
  ceres::Solver::Summary summary;
  SplineVariables start, gradient;
  for (int step = 0; step < kNewtonStepsPerRound; ++step) {
    state.hold_active_rows(problem, ws.knots);
    start = ws.knots;
    ceres::Solve(ws.options, &ws.solver_problem, &summary);
    iterations += summary.num_successful_steps + summary.num_unsuccessful_steps;
    if (summary.termination_type != ceres::CONVERGENCE) {
      return {to_solve_status(summary.termination_type), ceres::TerminationTypeToString(summary.termination_type)};
    }
    // The minimiser of the held rows' least squares holds exactly the rows active there: it
    // minimises phi.
    if (state.holds_the_active_rows(problem, ws.knots)) return {};
    // Otherwise a descent direction of phi (its generalised Hessian at `start` is positive definite).
    const SplineVariables direction = ws.knots - start;
    state.merit_gradient(problem, start, gradient);
    const double slope = gradient.dot(direction);
    const double at_start = state.merit(problem, start);
    double t = 1.0;
    while (t > kShortestStep &&
           state.merit(problem, start + t * direction) > at_start + kSufficientDecrease * t * slope) {
      t *= 0.5;
    }
    ws.knots = start + t * direction;
  }
  return {SolveStatus::IterationLimit, "semismooth Newton: steps exhausted"};
}

class CeresSplineBackend {
 public:
  CeresSplineBackend(const SolverSettings& settings, const SplineZmpProblem& problem) : session_(settings, problem) {}

  BackendReport solve(SplineVariables& knots) {
    CeresSplineSession& ws = session_;
    const SplineZmpProblem& problem = ws.problem;
    // Every solve starts from the given knots (the footstep reference) with no multipliers: a
    // plan depends on its request only, never on what the workspace solved before.
    ws.knots = knots;
    ws.state.multipliers.setZero();
    const double curvature = problem.hessian.diagonal().maxCoeff();
    ws.state.penalty = kFirstPenalty * curvature;
    RoundResult result{SolveStatus::IterationLimit, "augmented Lagrangian: rounds exhausted"};
    int iterations = 0;
    double previous_violation = std::numeric_limits<double>::infinity();
    for (int round = 0; round < kAugmentedLagrangianRounds; ++round) {
      const RoundResult minimised = minimise_augmented_lagrangian(ws, iterations);
      if (minimised.status != SolveStatus::Solved) {
        result = minimised;
        break;
      }
      double violation = 0.0;
      for (int i = 0; i < problem.support_rows; ++i) {
        const double row = problem.support_matrix.row(i).dot(ws.knots) - problem.support_bound(i);
        ws.state.multipliers(i) = std::max(0.0, ws.state.multipliers(i) + ws.state.penalty * row);
        violation = std::max(violation, row);
      }
      if (violation <= kAugmentedLagrangianTolerance) {
        result = {SolveStatus::Solved, "augmented Lagrangian converged"};
        break;
      }
      if (violation > 0.25 * previous_violation) {
        ws.state.penalty = std::min(kPenaltyGrowth * ws.state.penalty, kLargestPenalty * curvature);
      }
      previous_violation = violation;
    }
    knots = ws.knots;
    return {result.status, iterations, result.detail};
  }

 private:
  CeresSplineSession session_;
};

}  // namespace

void register_ceres_planners(Registries& registries) {
  add_spline_planner<CeresSplineBackend>(
      registries, {.name = "nls-ceres",
                   .solver = "Ceres in an augmented Lagrangian",
                   .method = "Ceres least squares in an augmented Lagrangian",
                   .iterations = "Ceres trust-region steps, summed over the semismooth Newton steps and "
                                 "augmented-Lagrangian rounds"});
}

}  // namespace pedilab

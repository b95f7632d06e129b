#pragma once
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

#include <memory>

#include "baselines/spline/spline_zmp_problem.hpp"
#include "core/planning/planner.hpp"

namespace pedilab {

inline constexpr double kAugmentedLagrangianTolerance = 1e-9;  // [m]
inline constexpr int kAugmentedLagrangianRounds = 30;
inline constexpr int kNewtonStepsPerRound = 50;

// Ceres' problem and the data it reads, kept out of this header.
struct CeresSplineWorkspace final : PlannerWorkspace {
  CeresSplineWorkspace();
  ~CeresSplineWorkspace() override;
  struct Session;
  std::unique_ptr<Session> session;  // set by the planner that creates the workspace
};

class CeresSplinePlanner final : public PlannerWith<CeresSplineWorkspace> {
 public:
  // Throws std::invalid_argument for options check_spline_zmp_options refuses.
  CeresSplinePlanner(const PlannerSettings& settings, const SplineZmpOptions& options)
      : PlannerWith(settings), options_(options) {
    check_spline_zmp_options(options_, settings.sole);
  }

 protected:
  std::unique_ptr<CeresSplineWorkspace> create_workspace() const override;
  void plan_axes(const PlanRequest& request, CeresSplineWorkspace& workspace,
                 IntervalPlan& out) const override;

 private:
  SplineZmpOptions options_;
};

}  // namespace pedilab

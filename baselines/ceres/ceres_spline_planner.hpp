#pragma once
// nls-ceres: the spline-ZMP problem of spline/spline_zmp_problem.hpp as a bounded least-squares
// problem for Ceres: two parameter blocks (the x and y knots), one residual block per axis (the
// goal terms (xi - xi_d)/sqrt(q) and the smoothness residuals, exact constant Jacobian), and the
// support region as parameter bounds on the knots, since Ceres has no general inequalities: the
// support sole where it applies, else the box inside the hull of both soles. So it constrains the
// knots only, not the midpoints, and the hull through an inscribed box (the hull itself when the
// feet stand side by side); where no bound is active it solves nlp-ipopt's problem exactly.

#include <memory>

#include "baselines/spline/spline_zmp_problem.hpp"
#include "core/planning/planner.hpp"

namespace pedilab {

// Ceres' problem and the data it reads, kept out of this header.
struct CeresSplineWorkspace final : PlannerWorkspace {
  CeresSplineWorkspace();
  ~CeresSplineWorkspace() override;
  struct Session;
  std::unique_ptr<Session> session;  // set by the planner that creates the workspace
};

class CeresSplinePlanner final : public PlannerWith<CeresSplineWorkspace> {
 public:
  CeresSplinePlanner(const PlannerSettings& settings, const SplineZmpOptions& options)
      : PlannerWith(settings), options_(options) {}

 protected:
  std::unique_ptr<CeresSplineWorkspace> create_workspace() const override;
  void plan_axes(const PlanRequest& request, CeresSplineWorkspace& workspace,
                 IntervalPlan& out) const override;

 private:
  SplineZmpOptions options_;
};

}  // namespace pedilab

#pragma once
// nlp-qp: the spline-ZMP problem of spline/spline_zmp_problem.hpp (the same convex QP nlp-ipopt,
// nlp-nlopt and nls-ceres solve) by the dense Goldfarb-Idnani dual active-set solver
// (qp/dense_qp.hpp): H = blockdiag(J^T J), g = J^T r0, the support rows as A_in p <= b_in, in
// metres, held to 1e-9 m. What the formulation costs with a solver made for it, beside what it
// costs through Ipopt, NLopt and Ceres. Each interval is solved cold (no warm start across plan()
// calls: a plan depends on its request only). Allocation-free when warm: the problem and the
// solver's storage are fixed-size or sized once in the workspace.

#include <memory>

#include "baselines/qp/dense_qp.hpp"
#include "baselines/spline/spline_zmp_problem.hpp"
#include "core/planning/planner.hpp"

namespace pedilab {

struct QpSplineWorkspace final : PlannerWorkspace {
  explicit QpSplineWorkspace(const SolverSettings& settings);
  SplineZmpProblem problem;
  DenseQpSolver qp;
};

class QpSplinePlanner final : public PlannerWith<QpSplineWorkspace> {
 public:
  // Throws std::invalid_argument for options check_spline_zmp_options refuses.
  QpSplinePlanner(const PlannerSettings& settings, const SplineZmpOptions& options)
      : PlannerWith(settings), options_(options) {
    check_spline_zmp_options(options_, settings.sole);
  }

 protected:
  std::unique_ptr<QpSplineWorkspace> create_workspace() const override;
  void plan_axes(const PlanRequest& request, QpSplineWorkspace& workspace, IntervalPlan& out) const override;

 private:
  SplineZmpOptions options_;
};

}  // namespace pedilab

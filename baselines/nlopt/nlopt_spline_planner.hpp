#pragma once
// nlp-nlopt: the spline-ZMP problem of spline/spline_zmp_problem.hpp (the same problem as
// nlp-ipopt) posed to NLopt's SLSQP: objective and gradient exact, the support inequalities as one
// vector constraint with its exact Jacobian, stopping on xtol_rel and ftol_rel. NLopt's result is
// reported; a point outside the support region beyond 1e-7 m is Infeasible whatever NLopt says.

#include <memory>

#include "baselines/spline/spline_zmp_problem.hpp"
#include "core/planning/planner.hpp"

namespace pedilab {

// NLopt's optimizer and the problem it solves, kept out of this header.
struct NloptSplineWorkspace final : PlannerWorkspace {
  NloptSplineWorkspace();
  ~NloptSplineWorkspace() override;
  struct Session;
  std::unique_ptr<Session> session;  // set by the planner that creates the workspace
};

class NloptSplinePlanner final : public PlannerWith<NloptSplineWorkspace> {
 public:
  // Throws std::invalid_argument for options check_spline_zmp_options refuses.
  NloptSplinePlanner(const PlannerSettings& settings, const SplineZmpOptions& options)
      : PlannerWith(settings), options_(options) {
    check_spline_zmp_options(options_, settings.sole);
  }

 protected:
  std::unique_ptr<NloptSplineWorkspace> create_workspace() const override;
  void plan_axes(const PlanRequest& request, NloptSplineWorkspace& workspace,
                 IntervalPlan& out) const override;

 private:
  SplineZmpOptions options_;
};

}  // namespace pedilab

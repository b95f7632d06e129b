#pragma once
// nlp-ipopt: the spline-ZMP problem of spline/spline_zmp_problem.hpp (18 knot values, goal terms
// with the paper's q weights plus ZMP smoothness and centring, the ZMP inside the support region
// shrunk by the margin at 33 samples) posed to Ipopt as an NLP with exact first and (constant)
// second derivatives and the sparse constraint Jacobian, the objective scaled to O(1). Its status
// is reported; a point outside the shrunk region beyond 1e-7 m is Infeasible whatever Ipopt says.

#include <memory>

#include "baselines/spline/spline_zmp_problem.hpp"
#include "core/planning/planner.hpp"

namespace pedilab {

// Ipopt's application and the problem it solves, kept out of this header.
struct IpoptSplineWorkspace final : PlannerWorkspace {
  IpoptSplineWorkspace();
  ~IpoptSplineWorkspace() override;
  struct Session;
  std::unique_ptr<Session> session;  // set by the planner that creates the workspace
};

class IpoptSplinePlanner final : public PlannerWith<IpoptSplineWorkspace> {
 public:
  // Throws std::invalid_argument for options check_spline_zmp_options refuses.
  IpoptSplinePlanner(const PlannerSettings& settings, const SplineZmpOptions& options)
      : PlannerWith(settings), options_(options) {
    check_spline_zmp_options(options_, settings.sole);
  }

 protected:
  std::unique_ptr<IpoptSplineWorkspace> create_workspace() const override;
  void plan_axes(const PlanRequest& request, IpoptSplineWorkspace& workspace,
                 IntervalPlan& out) const override;

 private:
  SplineZmpOptions options_;
};

}  // namespace pedilab

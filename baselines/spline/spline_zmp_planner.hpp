#pragma once
// The spline-ZMP planner over any solver backend: poses the problem of spline_zmp_problem.hpp,
// starts the backend from its initial guess (the footstep reference) and ends the plan the same
// way for every backend (finish_spline_plan). Backend: see common/solver_backend.hpp, with
// Problem = SplineZmpProblem and Variables = SplineVariables (the x knots, then the y knots).
// Each interval is solved cold: a plan depends on its request only.

#include <memory>

#include "baselines/common/solver_backend.hpp"
#include "baselines/spline/spline_zmp_problem.hpp"
#include "core/planning/planner.hpp"

namespace pedilab {

template <class Backend>
using SplineZmpWorkspace = BackendWorkspace<PlannerWorkspace, SplineZmpProblem, Backend>;

template <class Backend>
class SplineZmpPlanner final : public PlannerWith<SplineZmpWorkspace<Backend>> {
 public:
  // Throws std::invalid_argument for options check_spline_zmp_options refuses.
  SplineZmpPlanner(const PlannerSettings& settings, const SplineZmpOptions& options)
      : PlannerWith<SplineZmpWorkspace<Backend>>(settings), options_(options) {
    check_spline_zmp_options(options_, settings.sole);
  }

 protected:
  std::unique_ptr<SplineZmpWorkspace<Backend>> create_workspace() const override {
    return std::make_unique<SplineZmpWorkspace<Backend>>(this->settings().solver);
  }
  void plan_axes(const PlanRequest&, SplineZmpWorkspace<Backend>& ws, IntervalPlan& out) const override {
    pose_spline_problem(out, this->settings().sole, options_, ws.problem);
    SplineVariables knots = ws.problem.initial_guess;
    const BackendReport report = ws.backend.solve(knots);
    finish_spline_plan(ws.problem, knots, report, out);
  }

 private:
  SplineZmpOptions options_;
};

}  // namespace pedilab

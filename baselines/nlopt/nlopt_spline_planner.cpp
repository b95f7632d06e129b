// nlp-nlopt: the spline-ZMP problem with SLSQP (see nlopt_spline_planner.hpp).
// What NLopt allocates: the optimizer once per workspace; per interval the constraint record
// (its row count changes with the support polygon, so it is replaced) and, inside optimize(),
// SLSQP's work arrays.
#include "baselines/nlopt/nlopt_spline_planner.hpp"

#include <vector>

#include "baselines/common/solve_outcome.hpp"
#include "baselines/nlopt/nlopt_status.hpp"

namespace pedilab {

namespace {

double objective(unsigned, const double* x, double* gradient, void* data) {
  const auto& problem = *static_cast<const SplineZmpProblem*>(data);
  const auto p = SplineVariables::Map(x);
  if (gradient != nullptr) {
    SplineVariables g;
    problem.gradient(p, g);
    SplineVariables::Map(gradient) = g;
  }
  return problem.cost(p);
}

// result = support_matrix p - support_bound (<= 0); gradient: the rows, NLopt's row-major m x n.
void support(unsigned m, double* result, unsigned, const double* x, double* gradient, void* data) {
  const auto& problem = *static_cast<const SplineZmpProblem*>(data);
  const auto p = SplineVariables::Map(x);
  for (unsigned i = 0; i < m; ++i) {
    const int row = static_cast<int>(i);
    result[i] = problem.support_matrix.row(row).dot(p) - problem.support_bound(row);
    if (gradient != nullptr) {
      SplineVariables::Map(gradient + i * kSplineVariables) = problem.support_matrix.row(row).transpose();
    }
  }
}

}  // namespace

struct NloptSplineWorkspace::Session {
  explicit Session(const SolverSettings& settings) : optimizer(nlopt::LD_SLSQP, kSplineVariables) {
    optimizer.set_min_objective(objective, &problem);
    optimizer.set_xtol_rel(settings.tolerance);
    optimizer.set_ftol_rel(settings.tolerance);
    optimizer.set_maxeval(settings.max_iterations);
    tolerances.reserve(kMaxSupportRows);
  }
  SplineZmpProblem problem;
  nlopt::opt optimizer;
  std::vector<double> tolerances;
  std::vector<double> x = std::vector<double>(kSplineVariables);
};

NloptSplineWorkspace::NloptSplineWorkspace() = default;
NloptSplineWorkspace::~NloptSplineWorkspace() = default;

std::unique_ptr<NloptSplineWorkspace> NloptSplinePlanner::create_workspace() const {
  auto workspace = std::make_unique<NloptSplineWorkspace>();
  workspace->session = std::make_unique<NloptSplineWorkspace::Session>(settings().solver);
  return workspace;
}

void NloptSplinePlanner::plan_axes(const PlanRequest&, NloptSplineWorkspace& workspace,
                                   IntervalPlan& out) const {
  NloptSplineWorkspace::Session& ws = *workspace.session;
  pose_spline_problem(out, settings().sole, options_, ws.problem);
  ws.tolerances.assign(static_cast<std::size_t>(ws.problem.support_rows), 0.1 * kSupportConstraintTolerance);
  ws.optimizer.remove_inequality_constraints();
  ws.optimizer.add_inequality_mconstraint(support, &ws.problem, ws.tolerances);
  auto p = SplineVariables::Map(ws.x.data());
  p = ws.problem.initial_guess;
  const NloptOutcome outcome = run_nlopt(ws.optimizer, ws.x);
  finish_spline_plan(ws.problem, p, outcome.status, outcome.evaluations, outcome.name, out);
}

}  // namespace pedilab

// nlp-qp: the spline-ZMP QP by the dense Goldfarb-Idnani solver (see qp_spline_planner.hpp).
#include "baselines/qp/qp_spline_planner.hpp"

#include <limits>

namespace pedilab {

namespace {

// Rows hold to a hundredth of the tolerance classify_outcome applies (the rows are in metres).
constexpr double kRowTolerance = 1e-9;

DenseQpSettings qp_settings(const SolverSettings& settings) {
  return {.max_iterations = settings.max_iterations, .feasibility_tolerance = kRowTolerance};
}

}  // namespace

QpSplineWorkspace::QpSplineWorkspace(const SolverSettings& settings)
    : qp({.variables = kSplineVariables, .inequalities = kMaxSupportRows}, qp_settings(settings)) {}

std::unique_ptr<QpSplineWorkspace> QpSplinePlanner::create_workspace() const {
  return std::make_unique<QpSplineWorkspace>(settings().solver);
}

void QpSplinePlanner::plan_axes(const PlanRequest&, QpSplineWorkspace& ws, IntervalPlan& out) const {
  SplineZmpProblem& problem = ws.problem;
  pose_spline_problem(out, settings().sole, options_, problem);
  const int rows = problem.support_rows;
  // J^T J is positive definite while the goal terms weigh both ZMP ends and the COM; a failure
  // leaves NaN knots, which finish_interval refuses as a NumericalError.
  SplineVariables knots = SplineVariables::Constant(std::numeric_limits<double>::quiet_NaN());
  SolveStatus reported = SolveStatus::NumericalFailure;
  if (ws.qp.set_hessian(problem.hessian)) {
    reported = ws.qp.solve(problem.linear_term, problem.support_matrix.topRows(rows),
                           problem.support_bound.head(rows));
    knots = ws.qp.solution();  // the last iterate when not solved: never marked solved
  }
  finish_spline_plan(problem, knots, reported, ws.qp.iterations(),
                     reported == SolveStatus::Solved ? "Goldfarb-Idnani dual active set" : to_string(reported), out);
}

}  // namespace pedilab

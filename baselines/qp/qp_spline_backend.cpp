// nlp-qp's backend: the spline-ZMP QP by the dense Goldfarb-Idnani solver (see qp_spline_backend.hpp).
#include "baselines/qp/qp_spline_backend.hpp"

#include <limits>

namespace pedilab {

namespace {

// Rows hold to a hundredth of the tolerance classify_outcome applies (the rows are in metres).
constexpr double kRowTolerance = 1e-9;

DenseQpSettings qp_settings(const SolverSettings& settings) {
  return {.max_iterations = settings.max_iterations, .feasibility_tolerance = kRowTolerance};
}

}  // namespace

DenseQpSplineBackend::DenseQpSplineBackend(const SolverSettings& settings, const SplineZmpProblem& problem)
    : problem_(problem), qp_({.variables = kSplineVariables, .inequalities = kMaxSupportRows}, qp_settings(settings)) {}

BackendReport DenseQpSplineBackend::solve(SplineVariables& knots) {
  // J^T J is positive definite while the goal terms weigh both ZMP ends and the COM; a failure
  // leaves NaN knots, which finish_interval refuses as a NumericalError.
  knots.setConstant(std::numeric_limits<double>::quiet_NaN());
  if (!qp_.set_hessian(problem_.hessian)) return {SolveStatus::NumericalFailure, 0, to_string(SolveStatus::NumericalFailure)};
  const int rows = problem_.support_rows;
  const SolveStatus reported =
      qp_.solve(problem_.linear_term, problem_.support_matrix.topRows(rows), problem_.support_bound.head(rows));
  knots = qp_.solution();  // the last iterate when not solved: never marked solved
  return {reported, qp_.iterations(),
          reported == SolveStatus::Solved ? "Goldfarb-Idnani dual active set" : to_string(reported)};
}

}  // namespace pedilab

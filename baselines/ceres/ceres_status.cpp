// Ceres status mapping and shared options (see ceres_status.hpp).
#include "baselines/ceres/ceres_status.hpp"

namespace pedilab {

SolveStatus to_solve_status(ceres::TerminationType termination) {
  switch (termination) {
    case ceres::CONVERGENCE:
    case ceres::USER_SUCCESS:
      return SolveStatus::Solved;
    case ceres::NO_CONVERGENCE:
      return SolveStatus::IterationLimit;
    case ceres::FAILURE:
    case ceres::USER_FAILURE:
      return SolveStatus::NumericalFailure;
  }
  return SolveStatus::NumericalFailure;
}

ceres::Solver::Options ceres_options(const SolverSettings& settings) {
  ceres::Solver::Options options;
  options.minimizer_type = ceres::TRUST_REGION;
  options.trust_region_strategy_type = ceres::LEVENBERG_MARQUARDT;
  options.linear_solver_type = ceres::DENSE_QR;
  options.num_threads = 1;
  options.max_num_iterations = settings.max_iterations;
  // A relative cost change of f stops at parameter errors of ~sqrt(f): square the tolerance so the
  // step-size and gradient tests decide.
  options.function_tolerance = settings.tolerance * settings.tolerance;
  options.gradient_tolerance = settings.tolerance;
  options.parameter_tolerance = settings.tolerance;
  // Every baseline's residuals are linear in its parameters, so the undamped (Gauss-Newton) step is
  // exact: start with a trust region too wide to damp it.
  options.initial_trust_region_radius = 1e16;
  options.logging_type = ceres::SILENT;
  options.minimizer_progress_to_stdout = false;
  return options;
}

ceres::Problem::Options borrowing_problem_options() {
  ceres::Problem::Options options;
  options.cost_function_ownership = ceres::DO_NOT_TAKE_OWNERSHIP;
  return options;
}

}  // namespace pedilab

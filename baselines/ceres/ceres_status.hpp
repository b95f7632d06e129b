#pragma once
// Ceres' verdict as a SolveStatus, and the solver and problem options every Ceres baseline shares.

#include <ceres/problem.h>
#include <ceres/solver.h>

#include "core/lipm/interval_solution.hpp"
#include "core/planning/settings.hpp"

namespace pedilab {

// CONVERGENCE and USER_SUCCESS -> Solved, NO_CONVERGENCE -> IterationLimit, FAILURE and
// USER_FAILURE -> NumericalFailure.
SolveStatus to_solve_status(ceres::TerminationType termination);

// Silent trust-region (Levenberg-Marquardt) with a dense QR linear solver on one thread, the
// tolerances and iteration limit of `settings`.
ceres::Solver::Options ceres_options(const SolverSettings& settings);

// A ceres::Problem that borrows its cost functions (they live in the backend beside it).
ceres::Problem::Options borrowing_problem_options();

}  // namespace pedilab

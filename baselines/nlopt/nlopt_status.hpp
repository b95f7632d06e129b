#pragma once
// Runs an NLopt optimisation and turns its result (returned or thrown by nlopt.hpp) into a
// backend report: SolveStatus, objective evaluations, NLopt's own result name.

#include <vector>

#include <nlopt.hpp>

#include "baselines/common/solver_backend.hpp"

namespace pedilab {

// Optimises in place from x. Success codes (SUCCESS, FTOL/XTOL_REACHED, ...) map to Solved — the
// caller still checks the constraints itself — MAXEVAL/MAXTIME_REACHED to IterationLimit,
// ROUNDOFF_LIMITED, FAILURE, FORCED_STOP and INVALID_ARGS to NumericalFailure.
BackendReport run_nlopt(nlopt::opt& optimizer, std::vector<double>& x);

}  // namespace pedilab

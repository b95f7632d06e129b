#pragma once
// Runs an NLopt optimisation and turns its result (returned or thrown by nlopt.hpp) into a
// SolveStatus and NLopt's own result name (static storage, for diagnostics.detail).

#include <vector>

#include <nlopt.hpp>

#include "core/lipm/interval_solution.hpp"

namespace pedilab {

struct NloptOutcome {
  SolveStatus status = SolveStatus::NumericalFailure;
  const char* name = "";
  int evaluations = 0;
};

// Optimises in place from x. Success codes (SUCCESS, FTOL/XTOL_REACHED, ...) map to Solved — the
// caller still checks the constraints itself — MAXEVAL/MAXTIME_REACHED to IterationLimit,
// ROUNDOFF_LIMITED, FAILURE, FORCED_STOP and INVALID_ARGS to NumericalFailure.
NloptOutcome run_nlopt(nlopt::opt& optimizer, std::vector<double>& x);

}  // namespace pedilab

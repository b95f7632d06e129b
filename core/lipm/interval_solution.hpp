#pragma once
// What every interval solver returns: the relaxed boundary values, the coefficients of the
// general solution and diagnostics.

#include "core/lipm/axis_types.hpp"
#include "core/lipm/boundary_map.hpp"

namespace pedilab {

enum class SolveStatus {
  Solved,            // converged to the solver's tolerance, constraints satisfied
  IterationLimit,    // stopped at the iteration limit
  Infeasible,        // stopped at a point violating the constraints (reported, never used)
  NumericalFailure,  // the solver broke down or produced a non-finite value
  Diverged,          // the planned COM left the reach of the support (the shared check of every
                     // planner, core/planning/com_reach.hpp; never a solver's own verdict)
};

const char* to_string(SolveStatus status);

struct SolveDiagnostics {
  SolveStatus status = SolveStatus::Solved;
  int iterations = 0;
  double constraint_violation = 0.0;  // max |D xi - s| at the returned point
  const char* detail = "";            // solver's own status name (static storage)
};

struct IntervalSolution {
  BoundaryValues boundary;  // xZ0, xZT, xGT, vT (m/s)
  double C1 = 0.0;          // coefficients of the form in use (eq. (22))
  double C2 = 0.0;
  SolutionForm form = SolutionForm::General;
  SolveDiagnostics diagnostics;
};

}  // namespace pedilab

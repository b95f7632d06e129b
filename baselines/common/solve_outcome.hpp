#pragma once
// How every baseline turns what its library reported into a SolveStatus. A non-finite point is a
// numerical failure; a point that violates its constraints beyond the tolerance is infeasible
// whatever the library claimed (NLopt's SLSQP reports XTOL_REACHED at such points, see
// /work/shared/notes/dependencies.md); otherwise the library's own verdict stands.

#include <Eigen/Core>

#include "baselines/common/solver_backend.hpp"
#include "core/lipm/interval_solution.hpp"

namespace pedilab {

// |D xi - s| a relaxed solution may show [m]: 1 nm, ~1000x the closed form's rounding (1e-12 m)
// and far below anything physical.
inline constexpr double kRelaxedConstraintTolerance = 1e-9;

// Violation of the support-region inequalities a planned ZMP may show at its samples [m] (0.1 um).
inline constexpr double kSupportConstraintTolerance = 1e-7;

SolveStatus classify_outcome(SolveStatus reported, bool finite, double violation, double tolerance);

// The shared end of a relaxed-QP solve: the solution of xi (C1, C2, |D xi - s|) and its
// diagnostics, classified against kRelaxedConstraintTolerance.
struct RelaxedProblem;
void finish_relaxed_solve(const RelaxedProblem& problem, const Eigen::Vector4d& xi, const BackendReport& report,
                          IntervalSolution& out);

}  // namespace pedilab

#pragma once
// How every baseline turns what its library reported into a SolveStatus. A non-finite point is a
// numerical failure; a point that violates its constraints beyond the tolerance is infeasible
// whatever the library claimed (NLopt's SLSQP reports XTOL_REACHED at such points, see
// /work/shared/notes/dependencies.md); otherwise the library's own verdict stands.

#include "core/lipm/interval_solution.hpp"

namespace pedilab {

// |D xi - s| a relaxed solution may show [m]: 1 nm, ~1000x the closed form's rounding (1e-12 m)
// and far below anything physical.
inline constexpr double kRelaxedConstraintTolerance = 1e-9;

// Violation of the support-region inequalities a planned ZMP may show at its samples [m] (0.1 um).
inline constexpr double kSupportConstraintTolerance = 1e-7;

SolveStatus classify_outcome(SolveStatus reported, bool finite, double violation, double tolerance);

}  // namespace pedilab

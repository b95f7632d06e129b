// Classification of a library's result into SolveStatus (see solve_outcome.hpp).
#include "baselines/common/solve_outcome.hpp"

#include <cmath>

namespace pedilab {

SolveStatus classify_outcome(SolveStatus reported, bool finite, double violation, double tolerance) {
  if (!finite || !std::isfinite(violation)) return SolveStatus::NumericalFailure;
  if (reported != SolveStatus::Solved) return reported;  // the library already says it failed
  return violation > tolerance ? SolveStatus::Infeasible : SolveStatus::Solved;
}

}  // namespace pedilab

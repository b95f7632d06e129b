// qp-ldlt: the relaxed problem of core/lipm/relaxed_problem.hpp through its KKT system and LDLT.
#include "baselines/qp/kkt_ldlt_backend.hpp"

#include <limits>

#include "baselines/qp/equality_qp.hpp"

namespace pedilab {

BackendReport KktLdltBackend::solve(Eigen::Vector4d& xi) const {
  Eigen::Vector2d multipliers;
  const bool factorised = solve_equality_qp<4, 2>(problem_.q.cwiseInverse(), problem_.xi_desired, problem_.D,
                                                  problem_.s, xi, multipliers);
  if (!factorised) xi.setConstant(std::numeric_limits<double>::quiet_NaN());
  return {SolveStatus::Solved, 0, factorised ? "KKT system by Eigen LDLT" : "KKT inertia wrong (rank-deficient D)"};
}

}  // namespace pedilab

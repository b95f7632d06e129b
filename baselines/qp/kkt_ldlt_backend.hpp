#pragma once
// qp-ldlt's backend: the relaxed QP (16)-(20) as a generic equality-constrained QP,
//   min 1/2 (xi - xi_d)^T Q^-1 (xi - xi_d)  s.t.  D xi = s,
// its 6x6 KKT system [[Q^-1, D^T], [D, 0]] factorised by Eigen's LDLT (qp/equality_qp.hpp). No
// closed form: a cross-check of planners/bcr to 1e-9. Fixed-size, allocation-free, no iteration;
// the start is ignored.

#include "baselines/common/solver_backend.hpp"
#include "core/lipm/relaxed_problem.hpp"

namespace pedilab {

class KktLdltBackend {
 public:
  KktLdltBackend(const SolverSettings&, const RelaxedProblem& problem) : problem_(problem) {}
  BackendReport solve(Eigen::Vector4d& xi) const;

 private:
  const RelaxedProblem& problem_;
};

}  // namespace pedilab

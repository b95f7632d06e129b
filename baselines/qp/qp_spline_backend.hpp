#pragma once
// nlp-qp's backend: the spline-ZMP problem of spline/spline_zmp_problem.hpp (the same convex QP
// nlp-ipopt, nlp-nlopt and nls-ceres solve) by the dense Goldfarb-Idnani dual active-set solver
// (qp/dense_qp.hpp): H = blockdiag(J^T J), g = J^T r0, the support rows as A_in p <= b_in, in
// metres, held to 1e-9 m. What the formulation costs with a solver made for it, beside what it
// costs through Ipopt, NLopt and Ceres. The dual method needs no start (the given knots are
// ignored). Allocation-free when warm: the solver's storage is sized once.

#include "baselines/common/solver_backend.hpp"
#include "baselines/qp/dense_qp.hpp"
#include "baselines/spline/spline_zmp_problem.hpp"

namespace pedilab {

class DenseQpSplineBackend {
 public:
  DenseQpSplineBackend(const SolverSettings& settings, const SplineZmpProblem& problem);
  BackendReport solve(SplineVariables& knots);

 private:
  const SplineZmpProblem& problem_;
  DenseQpSolver qp_;
};

}  // namespace pedilab

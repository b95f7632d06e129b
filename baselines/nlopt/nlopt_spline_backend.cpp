// nlp-nlopt: the spline-ZMP problem of spline/spline_zmp_problem.hpp (the same problem as
// nlp-ipopt) posed to NLopt's SLSQP: objective and gradient exact, the support inequalities as one
// vector constraint with its exact Jacobian, stopping on xtol_rel and ftol_rel. NLopt's result is
// reported; a point outside the support region beyond 1e-7 m is Infeasible whatever NLopt says.
// What NLopt allocates: the optimizer once per workspace; per interval the constraint record
// (its row count changes with the support polygon, so it is replaced) and, inside optimize(),
// SLSQP's work arrays.

#include <vector>

#include "baselines/common/backend_registration.hpp"
#include "baselines/common/solve_outcome.hpp"
#include "baselines/nlopt/nlopt_status.hpp"
#include "baselines/register.hpp"

namespace pedilab {

namespace {

double objective(unsigned, const double* x, double* gradient, void* data) {
  const auto& problem = *static_cast<const SplineZmpProblem*>(data);
  const auto p = SplineVariables::Map(x);
  if (gradient != nullptr) {
    SplineVariables g;
    problem.gradient(p, g);
    SplineVariables::Map(gradient) = g;
  }
  return problem.cost(p);
}

// result = support_matrix p - support_bound (<= 0); gradient: the rows, NLopt's row-major m x n.
void support(unsigned m, double* result, unsigned, const double* x, double* gradient, void* data) {
  const auto& problem = *static_cast<const SplineZmpProblem*>(data);
  const auto p = SplineVariables::Map(x);
  for (unsigned i = 0; i < m; ++i) {
    const int row = static_cast<int>(i);
    result[i] = problem.support_matrix.row(row).dot(p) - problem.support_bound(row);
    if (gradient != nullptr) {
      SplineVariables::Map(gradient + i * kSplineVariables) = problem.support_matrix.row(row).transpose();
    }
  }
}

class NloptSplineBackend {
 public:
  NloptSplineBackend(const SolverSettings& settings, const SplineZmpProblem& problem)
      : problem_(problem), optimizer_(nlopt::LD_SLSQP, kSplineVariables) {
    optimizer_.set_min_objective(objective, data());
    optimizer_.set_xtol_rel(settings.tolerance);
    optimizer_.set_ftol_rel(settings.tolerance);
    optimizer_.set_maxeval(settings.max_iterations);
    tolerances_.reserve(kMaxSupportRows);
  }

  BackendReport solve(SplineVariables& knots) {
    // The support polygon's row count changes from interval to interval.
    tolerances_.assign(static_cast<std::size_t>(problem_.support_rows), 0.1 * kSupportConstraintTolerance);
    optimizer_.remove_inequality_constraints();
    optimizer_.add_inequality_mconstraint(support, data(), tolerances_);
    SplineVariables::Map(x_.data()) = knots;
    const BackendReport report = run_nlopt(optimizer_, x_);
    knots = SplineVariables::Map(x_.data());
    return report;
  }

 private:
  void* data() const { return const_cast<SplineZmpProblem*>(&problem_); }  // the callbacks only read it

  const SplineZmpProblem& problem_;
  nlopt::opt optimizer_;
  std::vector<double> tolerances_;
  std::vector<double> x_ = std::vector<double>(kSplineVariables);
};

}  // namespace

void register_nlopt_planners(Registries& registries) {
  add_spline_planner<NloptSplineBackend>(registries, {.name = "nlp-nlopt",
                                                      .solver = "SLSQP",
                                                      .method = "NLopt SLSQP",
                                                      .iterations = "SLSQP objective evaluations"});
}

}  // namespace pedilab

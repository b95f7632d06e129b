// nlopt: the relaxed QP (16)-(20) posed to NLopt's SLSQP with analytic gradients: objective
// 1/2 (xi - xi_d)^T Q^-1 (xi - xi_d), the vector equality constraint D xi - s = 0, started from
// xi_d. Stopping on both xtol_rel and ftol_rel (with xtol_rel alone SLSQP stopped at infeasible
// points); whatever NLopt reports, a point with |D xi - s| > 1e-9 m is Infeasible.
// What NLopt allocates: the optimizer object and its callback records once per workspace;
// SLSQP's work arrays on every optimize() call (inside NLopt, not avoidable through its API).

#include <vector>

#include "baselines/common/backend_registration.hpp"
#include "baselines/nlopt/nlopt_status.hpp"
#include "baselines/register.hpp"

namespace pedilab {

namespace {

double objective(unsigned, const double* x, double* gradient, void* data) {
  const auto& problem = *static_cast<const RelaxedProblem*>(data);
  const Eigen::Map<const Eigen::Vector4d> xi(x);
  if (gradient != nullptr) {
    Eigen::Vector4d::Map(gradient) = (xi - problem.xi_desired).cwiseQuotient(problem.q);
  }
  return relaxed_cost(problem, xi);
}

// result = D xi - s; gradient is the 2x4 Jacobian in row-major order, i.e. D.
void equality(unsigned, double* result, unsigned, const double* x, double* gradient, void* data) {
  const auto& problem = *static_cast<const RelaxedProblem*>(data);
  Eigen::Vector2d::Map(result) = constraint_residual(problem, Eigen::Map<const Eigen::Vector4d>(x));
  if (gradient != nullptr) Eigen::Matrix<double, 2, 4, Eigen::RowMajor>::Map(gradient) = problem.D;
}

class NloptRelaxedBackend {
 public:
  NloptRelaxedBackend(const SolverSettings& settings, const RelaxedProblem& problem) : optimizer_(nlopt::LD_SLSQP, 4) {
    void* data = const_cast<RelaxedProblem*>(&problem);  // the callbacks only read it
    optimizer_.set_min_objective(objective, data);
    optimizer_.add_equality_mconstraint(equality, data, std::vector<double>(2, kRelaxedConstraintTolerance));
    optimizer_.set_xtol_rel(settings.tolerance);
    optimizer_.set_ftol_rel(settings.tolerance);
    optimizer_.set_maxeval(settings.max_iterations);
  }

  BackendReport solve(Eigen::Vector4d& xi) {
    Eigen::Vector4d::Map(x_.data()) = xi;
    const BackendReport report = run_nlopt(optimizer_, x_);
    xi = Eigen::Vector4d::Map(x_.data());
    return report;
  }

 private:
  nlopt::opt optimizer_;
  std::vector<double> x_ = std::vector<double>(4);
};

}  // namespace

void register_nlopt_solvers(Registries& registries) {
  add_cross_check<NloptRelaxedBackend>(
      registries, {.name = "nlopt",
                   .description = "relaxed QP (16)-(20) posed to NLopt SLSQP, analytic gradients",
                   .iterations = "SLSQP objective evaluations"});
}

}  // namespace pedilab

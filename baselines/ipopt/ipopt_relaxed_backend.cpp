// ipopt: the relaxed QP (16)-(20) posed to Ipopt as a general NLP (TNLP): 4 variables xi, the two
// equality constraints D xi = s, objective 1/2 (xi - xi_d)^T Q^-1 (xi - xi_d), exact gradient,
// Jacobian and (constant, diagonal) Hessian, started from xi_d. A cross-check of bcr to 1e-6;
// Ipopt's status is reported, and a point violating D xi = s is a failure whatever Ipopt says.

#include "baselines/common/backend_registration.hpp"
#include "baselines/ipopt/ipopt_session.hpp"
#include "baselines/register.hpp"

namespace pedilab {

namespace {

using Ipopt::Index;
using Ipopt::Number;

class RelaxedQpNlp final : public IpoptNlp<RelaxedProblem, Eigen::Vector4d> {
 public:
  using IpoptNlp::IpoptNlp;
  static constexpr bool kUserScaling = false;

  bool get_nlp_info(Index& n, Index& m, Index& nnz_jac_g, Index& nnz_h_lag,
                    IndexStyleEnum& index_style) override {
    n = 4;
    m = 2;
    nnz_jac_g = 8;  // D is stored dense
    nnz_h_lag = 4;  // diagonal Q^-1
    index_style = C_STYLE;
    return true;
  }

  bool get_bounds_info(Index n, Number* x_l, Number* x_u, Index m, Number* g_l, Number* g_u) override {
    for (Index i = 0; i < n; ++i) {
      x_l[i] = -2e19;  // beyond nlp_lower_bound_inf: unbounded
      x_u[i] = 2e19;
    }
    for (Index i = 0; i < m; ++i) g_l[i] = g_u[i] = problem.s(i);
    return true;
  }

  bool eval_f(Index, const Number* x, bool, Number& value) override {
    value = relaxed_cost(problem, Eigen::Map<const Eigen::Vector4d>(x));
    return true;
  }

  bool eval_grad_f(Index, const Number* x, bool, Number* gradient) override {
    Eigen::Vector4d::Map(gradient) =
        (Eigen::Map<const Eigen::Vector4d>(x) - problem.xi_desired).cwiseQuotient(problem.q);
    return true;
  }

  bool eval_g(Index, const Number* x, bool, Index, Number* g) override {
    Eigen::Vector2d::Map(g) = problem.D * Eigen::Map<const Eigen::Vector4d>(x);
    return true;
  }

  bool eval_jac_g(Index, const Number*, bool, Index, Index, Index* rows, Index* cols,
                  Number* values) override {
    SparseEntries jacobian(rows, cols, values);  // D, dense
    for (Index i = 0; i < 2; ++i) {
      for (Index j = 0; j < 4; ++j) jacobian.add(i, j, problem.D(i, j));
    }
    return true;
  }

  bool eval_h(Index, const Number*, bool, Number obj_factor, Index, const Number*, bool, Index,
              Index* rows, Index* cols, Number* values) override {
    SparseEntries hessian(rows, cols, values);  // diagonal Q^-1; the constraints are linear: no lambda term
    for (Index k = 0; k < 4; ++k) hessian.add(k, k, obj_factor / problem.q(k));
    return true;
  }
};

}  // namespace

void register_ipopt_solvers(Registries& registries) {
  add_cross_check<IpoptBackend<RelaxedQpNlp>>(
      registries, {.name = "ipopt",
                   .description = "relaxed QP (16)-(20) posed to Ipopt (interior point, exact Hessian)",
                   .iterations = "Ipopt iterations"});
}

}  // namespace pedilab

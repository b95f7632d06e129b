// ipopt: the relaxed problem of core/lipm/relaxed_problem.hpp as an Ipopt TNLP.
#include "baselines/ipopt/ipopt_interval_solver.hpp"

#include <cmath>
#include <limits>

#include "baselines/common/solve_outcome.hpp"
#include "baselines/ipopt/ipopt_session.hpp"
#include "core/lipm/relaxed_problem.hpp"

namespace pedilab {

namespace {

using Ipopt::Index;
using Ipopt::Number;

class RelaxedQpNlp final : public Ipopt::TNLP {
 public:
  RelaxedProblem problem;
  Eigen::Vector4d solution = Eigen::Vector4d::Constant(std::numeric_limits<double>::quiet_NaN());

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

  bool get_starting_point(Index, bool, Number* x, bool, Number*, Number*, Index, bool,
                          Number*) override {
    Eigen::Vector4d::Map(x) = problem.xi_desired;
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
    for (Index k = 0; k < 8; ++k) {
      const Index i = k / 4, j = k % 4;  // row-major over D
      if (values == nullptr) {
        rows[k] = i;
        cols[k] = j;
      } else {
        values[k] = problem.D(i, j);
      }
    }
    return true;
  }

  bool eval_h(Index, const Number*, bool, Number obj_factor, Index, const Number*, bool, Index,
              Index* rows, Index* cols, Number* values) override {
    for (Index k = 0; k < 4; ++k) {
      if (values == nullptr) {
        rows[k] = cols[k] = k;
      } else {
        values[k] = obj_factor / problem.q(k);  // the constraints are linear: no lambda term
      }
    }
    return true;
  }

  void finalize_solution(Ipopt::SolverReturn, Index, const Number* x, const Number*, const Number*,
                         Index, const Number*, const Number*, Number, const Ipopt::IpoptData*,
                         Ipopt::IpoptCalculatedQuantities*) override {
    solution = Eigen::Map<const Eigen::Vector4d>(x);
  }
};

struct IpoptIntervalWorkspace final : IntervalSolverWorkspace {
  explicit IpoptIntervalWorkspace(const SolverSettings& settings)
      : session(settings, /*linear=*/true, /*user_scaling=*/false), nlp(new RelaxedQpNlp) {}
  IpoptSession session;
  Ipopt::SmartPtr<RelaxedQpNlp> nlp;
};

}  // namespace

std::unique_ptr<IntervalSolverWorkspace> IpoptIntervalSolver::make_workspace() const {
  return std::make_unique<IpoptIntervalWorkspace>(settings_);
}

void IpoptIntervalSolver::solve(const IntervalProblem& problem, IntervalSolverWorkspace& workspace,
                                IntervalSolution& out) const {
  auto& ws = static_cast<IpoptIntervalWorkspace&>(workspace);
  RelaxedQpNlp& nlp = *ws.nlp;
  pose_relaxed_problem(problem, nlp.problem);
  nlp.solution.setConstant(std::numeric_limits<double>::quiet_NaN());  // unless Ipopt returns one
  const IpoptSession::Result result = ws.session.optimize(Ipopt::SmartPtr<Ipopt::TNLP>(ws.nlp));
  solution_from_xi(nlp.problem, nlp.solution, out);
  const bool finite = nlp.solution.allFinite() && std::isfinite(out.C1) && std::isfinite(out.C2);
  out.diagnostics.status = classify_outcome(to_solve_status(result.status), finite,
                                            out.diagnostics.constraint_violation,
                                            kRelaxedConstraintTolerance);
  out.diagnostics.iterations = result.iterations;
  out.diagnostics.detail = ipopt_status_name(result.status);
}

}  // namespace pedilab

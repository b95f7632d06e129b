// nlp-ipopt: the spline-ZMP problem as an Ipopt TNLP (see ipopt_spline_planner.hpp). What Ipopt
// allocates: see ipopt_session.hpp.
#include "baselines/ipopt/ipopt_spline_planner.hpp"

#include <bit>
#include <limits>

#include "baselines/ipopt/ipopt_session.hpp"

namespace pedilab {

namespace {

using Ipopt::Index;
using Ipopt::Number;

constexpr int kHessianEntries = 2 * kSplineKnots * (kSplineKnots + 1) / 2;  // two lower triangles

class SplineZmpNlp final : public Ipopt::TNLP {
 public:
  SplineZmpProblem problem;
  SplineVariables solution;

  bool get_nlp_info(Index& n, Index& m, Index& nnz_jac_g, Index& nnz_h_lag,
                    IndexStyleEnum& index_style) override {
    n = kSplineVariables;
    m = problem.support_rows;
    nnz_jac_g = 0;  // a row holds the knots of the axes its normal involves
    for (Index i = 0; i < m; ++i) {
      nnz_jac_g += kSplineKnots * std::popcount(problem.support_axes[static_cast<std::size_t>(i)]);
    }
    nnz_h_lag = kHessianEntries;
    index_style = C_STYLE;
    return true;
  }

  bool get_bounds_info(Index n, Number* x_l, Number* x_u, Index m, Number* g_l, Number* g_u) override {
    for (Index i = 0; i < n; ++i) {
      x_l[i] = -2e19;  // beyond nlp_lower_bound_inf: unbounded
      x_u[i] = 2e19;
    }
    for (Index i = 0; i < m; ++i) {
      g_l[i] = -2e19;
      g_u[i] = problem.support_bound(i);
    }
    return true;
  }

  // The cost is tiny in these units (a 1 cm ZMP change costs ~1e-4): scaled so that 1 cm costs
  // ~1, Ipopt's absolute complementarity tolerance does not leave the iterate micrometres inside
  // active constraints (ipopt and nlopt then agree to 5e-8 m instead of 2e-6 m).
  bool get_scaling_parameters(Number& obj_scaling, bool& use_x_scaling, Index, Number*,
                              bool& use_g_scaling, Index, Number*) override {
    constexpr double kLength = 0.01;  // [m]
    const double curvature = problem.hessian.diagonal().maxCoeff();
    obj_scaling = 1.0 / (curvature * kLength * kLength);
    use_x_scaling = false;
    use_g_scaling = false;
    return true;
  }

  bool get_starting_point(Index, bool, Number* x, bool, Number*, Number*, Index, bool,
                          Number*) override {
    SplineVariables::Map(x) = problem.initial_guess;
    return true;
  }

  bool eval_f(Index, const Number* x, bool, Number& value) override {
    value = problem.cost(SplineVariables::Map(x));
    return true;
  }

  bool eval_grad_f(Index, const Number* x, bool, Number* gradient) override {
    SplineVariables g;
    problem.gradient(SplineVariables::Map(x), g);
    SplineVariables::Map(gradient) = g;
    return true;
  }

  bool eval_g(Index, const Number* x, bool, Index m, Number* g) override {
    const auto p = SplineVariables::Map(x);
    for (Index i = 0; i < m; ++i) g[i] = problem.support_matrix.row(i).dot(p);
    return true;
  }

  bool eval_jac_g(Index, const Number*, bool, Index m, Index, Index* rows, Index* cols,
                  Number* values) override {
    Index k = 0;
    for (Index i = 0; i < m; ++i) {
      for (int a = 0; a < 2; ++a) {
        if (!(problem.support_axes[static_cast<std::size_t>(i)] & (1 << a))) continue;
        for (Index j = a * kSplineKnots; j < (a + 1) * kSplineKnots; ++j, ++k) {
          if (values == nullptr) {
            rows[k] = i;
            cols[k] = j;
          } else {
            values[k] = problem.support_matrix(i, j);
          }
        }
      }
    }
    return true;
  }

  bool eval_h(Index, const Number*, bool, Number obj_factor, Index, const Number*, bool, Index,
              Index* rows, Index* cols, Number* values) override {
    Index k = 0;  // lower triangles of the two axis blocks; the constraints are linear
    for (int a = 0; a < 2; ++a) {
      for (int i = 0; i < kSplineKnots; ++i) {
        for (int j = 0; j <= i; ++j, ++k) {
          if (values == nullptr) {
            rows[k] = a * kSplineKnots + i;
            cols[k] = a * kSplineKnots + j;
          } else {
            values[k] = obj_factor * problem.hessian(a * kSplineKnots + i, a * kSplineKnots + j);
          }
        }
      }
    }
    return true;
  }

  void finalize_solution(Ipopt::SolverReturn, Index, const Number* x, const Number*, const Number*,
                         Index, const Number*, const Number*, Number, const Ipopt::IpoptData*,
                         Ipopt::IpoptCalculatedQuantities*) override {
    solution = SplineVariables::Map(x);
  }
};

}  // namespace

struct IpoptSplineWorkspace::Session {
  explicit Session(const SolverSettings& settings)
      : application(settings, /*linear=*/true, /*user_scaling=*/true), nlp(new SplineZmpNlp) {}
  IpoptSession application;
  Ipopt::SmartPtr<SplineZmpNlp> nlp;
};

IpoptSplineWorkspace::IpoptSplineWorkspace() = default;
IpoptSplineWorkspace::~IpoptSplineWorkspace() = default;

std::unique_ptr<IpoptSplineWorkspace> IpoptSplinePlanner::create_workspace() const {
  auto workspace = std::make_unique<IpoptSplineWorkspace>();
  workspace->session = std::make_unique<IpoptSplineWorkspace::Session>(settings().solver);
  return workspace;
}

void IpoptSplinePlanner::plan_axes(const PlanRequest&, IpoptSplineWorkspace& workspace,
                                   IntervalPlan& out) const {
  IpoptSplineWorkspace::Session& ws = *workspace.session;
  SplineZmpNlp& nlp = *ws.nlp;
  pose_spline_problem(out, settings().sole, options_, nlp.problem);
  nlp.solution.setConstant(std::numeric_limits<double>::quiet_NaN());  // unless Ipopt returns one
  const IpoptSession::Result result = ws.application.optimize(Ipopt::SmartPtr<Ipopt::TNLP>(ws.nlp));
  finish_spline_plan(nlp.problem, nlp.solution, to_solve_status(result.status), result.iterations,
                     ipopt_status_name(result.status), out);
}

}  // namespace pedilab

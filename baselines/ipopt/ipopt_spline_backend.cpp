// nlp-ipopt: the spline-ZMP problem of spline/spline_zmp_problem.hpp (18 knot values, goal terms
// with the paper's q weights plus ZMP smoothness and centring, the ZMP inside the support region
// shrunk by the margin at 33 samples) posed to Ipopt as an NLP with exact first and (constant)
// second derivatives and the sparse constraint Jacobian, the objective scaled to O(1). Its status
// is reported; a point outside the shrunk region beyond 1e-7 m is Infeasible whatever Ipopt says.
//
// Ipopt's variables are the knots' offsets from the start (the footstep reference). In world
// coordinates the gradient J^T (J p + r0) at knots p metres from the origin cancels terms of size
// |J| |p|, so its rounding grows with the distance walked: at nlp-qp's optima on the sideways-
// drifting walk of tests/baselines/data/walk-lateral-drift.yaml (scaled as Ipopt sees it), 1.5e-14
// in the first interval, up to 2.6e-12 past 0.58 m, above Ipopt's tolerance (1e-12 on the scaled
// KKT error) in 6 of those 10 intervals. Ipopt then cannot converge: at steps[11] its dual
// infeasibility stayed at 1.1-3.8e-12 for 6 iterations of 1e-15 m steps, ending in
// Search_Direction_Becomes_Too_Small; the walk moved 10 m away converged on no interval, moved so
// that steps[11] starts at the origin on all. As offsets (centimetres wherever the walk is) the
// rounding is at most 2.7e-13 there. Not the cause: the objective scaling (it sets what 1e-12
// means), warm start (every interval starts cold), restoration (never entered), mu (at 1e-13).
// What Ipopt allocates: see ipopt_session.hpp.

#include <bit>

#include "baselines/common/backend_registration.hpp"
#include "baselines/ipopt/ipopt_session.hpp"
#include "baselines/register.hpp"

namespace pedilab {

namespace {

using Ipopt::Index;
using Ipopt::Number;

constexpr int kHessianEntries = 2 * kSplineKnots * (kSplineKnots + 1) / 2;  // two lower triangles

class SplineZmpNlp final : public IpoptNlp<SplineZmpProblem, SplineVariables> {
 public:
  using IpoptNlp::IpoptNlp;
  static constexpr bool kUserScaling = true;

  // Ipopt's variables are the offset d = p - origin from the start: the cost is the quadratic
  // d^T (1/2 H d + gradient at the origin) (the constant dropped), the rows A d <= b - A origin.
  void begin_solve(const SplineVariables& x) override {
    start = x;
    origin_ = x;
    problem.gradient(origin_, gradient_at_origin_);
    for (int i = 0; i < problem.support_rows; ++i) {
      shifted_bound_(i) = problem.support_bound(i) - problem.support_matrix.row(i).dot(origin_);
    }
  }

  bool get_starting_point(Index, bool, Number* x, bool, Number*, Number*, Index, bool, Number*) override {
    SplineVariables::Map(x).setZero();  // the start itself
    return true;
  }

  void finalize_solution(Ipopt::SolverReturn, Index, const Number* x, const Number*, const Number*, Index,
                         const Number*, const Number*, Number, const Ipopt::IpoptData*,
                         Ipopt::IpoptCalculatedQuantities*) override {
    solution = origin_ + SplineVariables::Map(x);
  }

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
      g_u[i] = shifted_bound_(i);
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

  bool eval_f(Index, const Number* x, bool, Number& value) override {
    const auto d = SplineVariables::Map(x);
    value = d.dot(0.5 * (problem.hessian * d) + gradient_at_origin_);
    return true;
  }

  bool eval_grad_f(Index, const Number* x, bool, Number* gradient) override {
    SplineVariables::Map(gradient) = problem.hessian * SplineVariables::Map(x) + gradient_at_origin_;
    return true;
  }

  bool eval_g(Index, const Number* x, bool, Index m, Number* g) override {
    const auto d = SplineVariables::Map(x);
    for (Index i = 0; i < m; ++i) g[i] = problem.support_matrix.row(i).dot(d);
    return true;
  }

  bool eval_jac_g(Index, const Number*, bool, Index m, Index, Index* rows, Index* cols,
                  Number* values) override {
    SparseEntries jacobian(rows, cols, values);  // a row holds the knots of the axes its normal involves
    for (Index i = 0; i < m; ++i) {
      for (int a = 0; a < 2; ++a) {
        if (!(problem.support_axes[static_cast<std::size_t>(i)] & (1 << a))) continue;
        for (Index j = a * kSplineKnots; j < (a + 1) * kSplineKnots; ++j) jacobian.add(i, j, problem.support_matrix(i, j));
      }
    }
    return true;
  }

  bool eval_h(Index, const Number*, bool, Number obj_factor, Index, const Number*, bool, Index,
              Index* rows, Index* cols, Number* values) override {
    SparseEntries hessian(rows, cols, values);  // lower triangles of the two axis blocks; the constraints are linear
    for (int a = 0; a < 2; ++a) {
      for (int i = a * kSplineKnots; i < (a + 1) * kSplineKnots; ++i) {
        for (int j = a * kSplineKnots; j <= i; ++j) hessian.add(i, j, obj_factor * problem.hessian(i, j));
      }
    }
    return true;
  }

 private:
  SplineVariables origin_;
  SplineVariables gradient_at_origin_;
  Eigen::Matrix<double, kMaxSupportRows, 1> shifted_bound_;  // b - A origin
};

}  // namespace

void register_ipopt_planners(Registries& registries) {
  add_spline_planner<IpoptBackend<SplineZmpNlp>>(
      registries,
      {.name = "nlp-ipopt", .solver = "Ipopt", .method = "Ipopt (interior point)", .iterations = "Ipopt iterations"});
}

}  // namespace pedilab

// The dense QP solver agrees with Ipopt (interior point, exact Hessian, tol 1e-10, its bounds not
// relaxed) on random feasible instances of several sizes, equalities included: the same minimiser
// to 1e-6 and the same optimal value to 1e-8 (relative), Ipopt being the less accurate of the two.
// (With Ipopt's default bound_relax_factor of 1e-8 its optimum lies outside the rows by as much and
// undercuts the exact optimum by up to 1e-7 relative.)
#include <gtest/gtest.h>

#include <limits>

#include <IpIpoptApplication.hpp>
#include <IpSolveStatistics.hpp>
#include <IpTNLP.hpp>

#include "baselines/ipopt/ipopt_session.hpp"
#include "baselines/qp/dense_qp.hpp"
#include "tests/mpc/random_qp.hpp"

namespace pedilab {
namespace {

using Ipopt::Index;
using Ipopt::Number;

// min 1/2 x^T H x + g^T x, [A_eq; A_in] x in [b_eq; -inf] .. [b_eq; b_in], dense Jacobian.
class DenseQpNlp final : public Ipopt::TNLP {
 public:
  explicit DenseQpNlp(const test::Qp& qp) : qp_(qp) {}
  Eigen::VectorXd solution;

  bool get_nlp_info(Index& n, Index& m, Index& nnz_jac_g, Index& nnz_h_lag, IndexStyleEnum& style) override {
    n = static_cast<Index>(qp_.H.rows());
    m = static_cast<Index>(qp_.A_eq.rows() + qp_.A_in.rows());
    nnz_jac_g = n * m;
    nnz_h_lag = n * (n + 1) / 2;
    style = C_STYLE;
    return true;
  }
  bool get_bounds_info(Index n, Number* x_l, Number* x_u, Index, Number* g_l, Number* g_u) override {
    for (Index i = 0; i < n; ++i) x_l[i] = -2e19, x_u[i] = 2e19;  // beyond nlp_*_bound_inf: free
    const auto m_eq = static_cast<Index>(qp_.A_eq.rows());
    for (Index i = 0; i < m_eq; ++i) g_l[i] = g_u[i] = qp_.b_eq(i);
    for (Index i = 0; i < qp_.A_in.rows(); ++i) g_l[m_eq + i] = -2e19, g_u[m_eq + i] = qp_.b_in(i);
    return true;
  }
  bool get_starting_point(Index n, bool, Number* x, bool, Number*, Number*, Index, bool, Number*) override {
    for (Index i = 0; i < n; ++i) x[i] = 0.0;
    return true;
  }
  bool eval_f(Index n, const Number* x, bool, Number& value) override {
    const auto v = Eigen::Map<const Eigen::VectorXd>(x, n);
    value = 0.5 * v.dot(qp_.H * v) + qp_.g.dot(v);
    return true;
  }
  bool eval_grad_f(Index n, const Number* x, bool, Number* gradient) override {
    Eigen::Map<Eigen::VectorXd>(gradient, n) = qp_.H * Eigen::Map<const Eigen::VectorXd>(x, n) + qp_.g;
    return true;
  }
  bool eval_g(Index n, const Number* x, bool, Index m, Number* g) override {
    const auto v = Eigen::Map<const Eigen::VectorXd>(x, n);
    auto out = Eigen::Map<Eigen::VectorXd>(g, m);
    out.head(qp_.A_eq.rows()) = qp_.A_eq * v;
    out.tail(qp_.A_in.rows()) = qp_.A_in * v;
    return true;
  }
  bool eval_jac_g(Index n, const Number*, bool, Index m, Index, Index* rows, Index* cols, Number* values) override {
    const auto m_eq = static_cast<Index>(qp_.A_eq.rows());
    for (Index i = 0; i < m; ++i) {
      for (Index j = 0; j < n; ++j) {
        const Index k = i * n + j;
        if (values == nullptr) {
          rows[k] = i;
          cols[k] = j;
        } else {
          values[k] = i < m_eq ? qp_.A_eq(i, j) : qp_.A_in(i - m_eq, j);
        }
      }
    }
    return true;
  }
  bool eval_h(Index n, const Number*, bool, Number obj_factor, Index, const Number*, bool, Index, Index* rows,
              Index* cols, Number* values) override {
    Index k = 0;
    for (Index i = 0; i < n; ++i) {
      for (Index j = 0; j <= i; ++j, ++k) {
        if (values == nullptr) {
          rows[k] = i;
          cols[k] = j;
        } else {
          values[k] = obj_factor * qp_.H(i, j);  // the constraints are linear
        }
      }
    }
    return true;
  }
  void finalize_solution(Ipopt::SolverReturn, Index n, const Number* x, const Number*, const Number*, Index,
                         const Number*, const Number*, Number, const Ipopt::IpoptData*,
                         Ipopt::IpoptCalculatedQuantities*) override {
    solution = Eigen::Map<const Eigen::VectorXd>(x, n);
  }

 private:
  const test::Qp& qp_;
};

TEST(DenseQpAgainstIpopt, SameMinimiserOnRandomInstances) {
  const std::lock_guard<std::mutex> lock(ipopt_mutex());
  Ipopt::SmartPtr<Ipopt::IpoptApplication> ipopt = new Ipopt::IpoptApplication(/*create_console_out=*/false);
  Ipopt::OptionsList& options = *ipopt->Options();
  options.SetIntegerValue("print_level", 0);
  options.SetStringValue("sb", "yes");
  options.SetNumericValue("tol", 1e-10);
  options.SetIntegerValue("max_iter", 1000);
  options.SetNumericValue("bound_relax_factor", 0.0);
  options.SetStringValue("hessian_constant", "yes");
  options.SetStringValue("jac_c_constant", "yes");
  options.SetStringValue("jac_d_constant", "yes");
  ASSERT_EQ(ipopt->Initialize(""), Ipopt::Solve_Succeeded);
  test::QpGenerator gen(21);
  int compared = 0;
  for (const test::QpShape shape : {test::QpShape{3, 0, 6}, test::QpShape{8, 2, 20}, test::QpShape{18, 0, 165},
                                    test::QpShape{32, 0, 96}, test::QpShape{12, 3, 24, 1, 6}}) {
    DenseQpSolver solver({shape.variables, shape.equalities + shape.redundant_equalities,
                          shape.inequalities + shape.duplicated_rows});
    for (int trial = 0; trial < 8; ++trial) {
      const test::Qp qp = gen.next(shape);
      ASSERT_TRUE(solver.set_hessian(qp.H));
      ASSERT_EQ(solver.solve(qp.g, qp.A_eq, qp.b_eq, qp.A_in, qp.b_in), SolveStatus::Solved);
      Ipopt::SmartPtr<DenseQpNlp> nlp = new DenseQpNlp(qp);
      const Ipopt::ApplicationReturnStatus status = ipopt->OptimizeTNLP(nlp);
      ASSERT_EQ(to_solve_status(status), SolveStatus::Solved) << ipopt_status_name(status);
      const Eigen::VectorXd x = solver.solution();
      const double scale = 1.0 + x.cwiseAbs().maxCoeff();
      EXPECT_LT((x - nlp->solution).cwiseAbs().maxCoeff(), 1e-6 * scale)
          << shape.variables << " variables, trial " << trial;
      const auto objective = [&](const Eigen::VectorXd& v) { return 0.5 * v.dot(qp.H * v) + qp.g.dot(v); };
      EXPECT_NEAR(solver.objective(), objective(nlp->solution), 1e-8 * (1.0 + std::abs(solver.objective())));
      EXPECT_LE(solver.objective(), objective(nlp->solution) + 1e-9 * (1.0 + std::abs(solver.objective())));
      ++compared;
    }
  }
  EXPECT_EQ(compared, 40);
}

}  // namespace
}  // namespace pedilab

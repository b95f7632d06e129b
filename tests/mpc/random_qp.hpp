#pragma once
// Reproducible random strictly convex QPs that are feasible by construction, and their KKT
// residuals, for the tests of the dense QP solver (baselines/qp/dense_qp.hpp).

#include <algorithm>
#include <random>

#include <Eigen/Core>

#include "baselines/qp/dense_qp.hpp"

namespace pedilab::test {

struct Qp {
  Eigen::MatrixXd H;
  Eigen::VectorXd g;
  Eigen::MatrixXd A_eq;
  Eigen::VectorXd b_eq;
  Eigen::MatrixXd A_in;
  Eigen::VectorXd b_in;
  Eigen::VectorXd known_solution;  // set for the degenerate-vertex instances, empty otherwise
};

struct QpShape {
  int variables = 4;
  int equalities = 0;
  int inequalities = 8;
  int redundant_equalities = 0;  // extra equality rows, combinations of the others (consistent)
  int duplicated_rows = 0;       // extra inequality rows, copies (some scaled) of others
  // The optimum is a point where more rows are tight than there are free directions, each with
  // a positive multiplier (g built from the KKT conditions): known_solution is that point.
  bool degenerate_vertex = false;
};

class QpGenerator {
 public:
  explicit QpGenerator(unsigned seed) : rng_(seed) {}

  Qp next(const QpShape& s) {
    const int n = s.variables;
    Qp qp;
    const Eigen::MatrixXd M = normal(n, n);
    qp.H = M * M.transpose() + 0.1 * Eigen::MatrixXd::Identity(n, n);
    const Eigen::VectorXd feasible = normal(n, 1);
    const int m_eq = s.equalities + s.redundant_equalities;
    qp.A_eq.resize(m_eq, n);
    qp.A_eq.topRows(s.equalities) = normal(s.equalities, n);
    for (int i = s.equalities; i < m_eq; ++i) {
      const int a = pick(s.equalities), b = pick(s.equalities);
      qp.A_eq.row(i) = 2.0 * qp.A_eq.row(a) - 0.5 * qp.A_eq.row(b);
    }
    qp.b_eq = qp.A_eq * feasible;
    const int m_in = s.inequalities + s.duplicated_rows;
    qp.A_in.resize(m_in, n);
    qp.A_in.topRows(s.inequalities) = normal(s.inequalities, n);
    Eigen::VectorXd slack(m_in);
    for (int i = 0; i < s.inequalities; ++i) {
      const bool tight = s.degenerate_vertex ? i < std::min(s.inequalities, n + 2) : uniform() < 0.25;
      slack(i) = tight ? 0.0 : std::abs(normal(1, 1)(0));
    }
    for (int i = s.inequalities; i < m_in; ++i) {
      const int a = pick(s.inequalities);
      const double scale = uniform() < 0.5 ? 1.0 : 3.0;
      qp.A_in.row(i) = scale * qp.A_in.row(a);
      slack(i) = scale * slack(a);
    }
    qp.b_in = qp.A_in * feasible + slack;
    if (s.degenerate_vertex) {
      // H x + g + A_eq^T lambda + A_in^T mu = 0 at `feasible`, mu > 0 on the tight rows.
      Eigen::VectorXd mu = Eigen::VectorXd::Zero(m_in);
      for (int i = 0; i < m_in; ++i) {
        if (slack(i) == 0.0) mu(i) = 0.5 + uniform();
      }
      const Eigen::VectorXd lambda = normal(m_eq, 1);
      qp.g = -qp.H * feasible - qp.A_in.transpose() * mu - qp.A_eq.transpose() * lambda;
      qp.known_solution = feasible;
    } else {
      qp.g = 3.0 * normal(n, 1);
    }
    return qp;
  }

  double uniform() { return std::uniform_real_distribution<double>(0.0, 1.0)(rng_); }

 private:
  Eigen::MatrixXd normal(int rows, int cols) {
    std::normal_distribution<double> d(0.0, 1.0);
    Eigen::MatrixXd m(rows, cols);
    for (Eigen::Index i = 0; i < m.size(); ++i) m.data()[i] = d(rng_);
    return m;
  }
  int pick(int count) { return std::uniform_int_distribution<int>(0, count - 1)(rng_); }

  std::mt19937_64 rng_;
};

// The four KKT residuals of a solution with its multipliers (dense_qp.hpp's convention).
struct KktResiduals {
  double stationarity = 0.0;     // |H x + g + A_eq^T lambda + A_in^T mu|_inf
  double primal = 0.0;           // max(|A_eq x - b_eq|, (A_in x - b_in)+)
  double dual = 0.0;             // max(-mu)+
  double complementarity = 0.0;  // max |mu_i (A_in x - b_in)_i|
};

inline KktResiduals kkt_residuals(const Qp& qp, const Eigen::VectorXd& x, const Eigen::VectorXd& lambda,
                                  const Eigen::VectorXd& mu) {
  KktResiduals r;
  const Eigen::VectorXd gradient = qp.H * x + qp.g + qp.A_eq.transpose() * lambda + qp.A_in.transpose() * mu;
  r.stationarity = gradient.cwiseAbs().maxCoeff();
  const Eigen::VectorXd row = qp.A_in * x - qp.b_in;
  if (qp.A_eq.rows() > 0) r.primal = (qp.A_eq * x - qp.b_eq).cwiseAbs().maxCoeff();
  if (row.size() > 0) {
    r.primal = std::max(r.primal, row.maxCoeff());
    r.dual = std::max(0.0, -mu.minCoeff());
    r.complementarity = mu.cwiseProduct(row).cwiseAbs().maxCoeff();
  }
  return r;
}

inline KktResiduals kkt_residuals(const Qp& qp, const DenseQpSolver& solver) {
  return kkt_residuals(qp, solver.solution(), solver.equality_multipliers(), solver.inequality_multipliers());
}

}  // namespace pedilab::test

// Goldfarb-Idnani dual active set on a dense strictly convex QP (see dense_qp.hpp).
#include "baselines/qp/dense_qp.hpp"

#include <cmath>
#include <initializer_list>
#include <limits>
#include <stdexcept>

#include <Eigen/Jacobi>

namespace pedilab {

namespace {

constexpr double kInfinity = std::numeric_limits<double>::infinity();

// A constraint whose normal keeps less than this share of its length (in the H^-1 metric) outside
// the span of the active normals is treated as linearly dependent on them: adding it would divide
// by that remainder squared. 1e-12 leaves four digits above rounding.
constexpr double kDependence = 1e-12;

}  // namespace

struct DenseQpSolver::Rows {
  const Eigen::Ref<const Eigen::VectorXd>& g;
  const Eigen::Ref<const Eigen::MatrixXd>& A_eq;
  const Eigen::Ref<const Eigen::VectorXd>& b_eq;
  const Eigen::Ref<const Eigen::MatrixXd>& A_in;
  const Eigen::Ref<const Eigen::VectorXd>& b_in;
};

DenseQpSolver::DenseQpSolver(DenseQpSize capacity, DenseQpSettings settings)
    : capacity_(capacity), settings_(settings) {
  if (capacity.variables < 1 || capacity.equalities < 0 || capacity.inequalities < 0) {
    throw std::invalid_argument("DenseQpSolver: at least one variable, no negative row count");
  }
  if (settings.max_iterations < 0 || !(settings.feasibility_tolerance >= 0.0)) {
    throw std::invalid_argument("DenseQpSolver: max_iterations and feasibility_tolerance must be >= 0");
  }
  const int n = capacity.variables;
  L_.setZero(n, n);
  J0_.setZero(n, n);
  J_.setZero(n, n);
  R_.setZero(n, n);
  for (Eigen::VectorXd* v : std::initializer_list<Eigen::VectorXd*>{&x_, &u_, &d_, &z_, &r_, &normal_, &w_}) {
    v->setZero(n);
  }
  slot_row_.setZero(n);
  active_rows_.setZero(n);
  slack_.setZero(capacity.inequalities);
  mu_.setZero(capacity.inequalities);
  row_active_.setZero(capacity.inequalities);
  lambda_.setZero(capacity.equalities);
  equality_skipped_.setZero(capacity.equalities);
}

bool DenseQpSolver::set_hessian(const Eigen::Ref<const Eigen::MatrixXd>& H) {
  const auto n = static_cast<int>(H.rows());
  if (H.cols() != n || n < 1 || n > capacity_.variables) {
    throw std::invalid_argument("DenseQpSolver::set_hessian: H must be square and within the capacity");
  }
  n_h_ = n;
  hessian_ok_ = false;
  if (!H.allFinite()) return false;
  // Cholesky by columns (the lower triangle of H), then L^-1 by forward substitution: plain loops,
  // so nothing in here can reach Eigen's heap.
  double largest_diagonal = 0.0;
  for (int j = 0; j < n; ++j) largest_diagonal = std::max(largest_diagonal, std::abs(H(j, j)));
  const double pivot_floor = n * std::numeric_limits<double>::epsilon() * largest_diagonal;
  auto L = L_.topLeftCorner(n, n);
  L.setZero();
  for (int j = 0; j < n; ++j) {
    double pivot = H(j, j);
    for (int k = 0; k < j; ++k) pivot -= L(j, k) * L(j, k);
    if (!(pivot > pivot_floor)) return false;  // not (numerically) positive definite
    L(j, j) = std::sqrt(pivot);
    for (int i = j + 1; i < n; ++i) {
      double v = H(i, j);
      for (int k = 0; k < j; ++k) v -= L(i, k) * L(j, k);
      L(i, j) = v / L(j, j);
    }
  }
  auto J0 = J0_.topLeftCorner(n, n);  // J0 = L^-T: its transpose L^-1 is lower triangular
  J0.setZero();
  for (int c = 0; c < n; ++c) {
    J0(c, c) = 1.0 / L(c, c);
    for (int i = c + 1; i < n; ++i) {
      double v = 0.0;
      for (int k = c; k < i; ++k) v += L(i, k) * J0(c, k);
      J0(c, i) = -v / L(i, i);
    }
  }
  hessian_ok_ = J0.allFinite();
  return hessian_ok_;
}

SolveStatus DenseQpSolver::solve(const Eigen::Ref<const Eigen::VectorXd>& g,
                                 const Eigen::Ref<const Eigen::MatrixXd>& A_in,
                                 const Eigen::Ref<const Eigen::VectorXd>& b_in, std::span<const int> warm_start) {
  const Eigen::Map<const Eigen::MatrixXd> no_rows(nullptr, 0, g.size());
  const Eigen::Map<const Eigen::VectorXd> no_values(nullptr, 0);
  return solve(g, no_rows, no_values, A_in, b_in, warm_start);
}

SolveStatus DenseQpSolver::solve(const Eigen::Ref<const Eigen::VectorXd>& g,
                                 const Eigen::Ref<const Eigen::MatrixXd>& A_eq,
                                 const Eigen::Ref<const Eigen::VectorXd>& b_eq,
                                 const Eigen::Ref<const Eigen::MatrixXd>& A_in,
                                 const Eigen::Ref<const Eigen::VectorXd>& b_in, std::span<const int> warm_start) {
  const auto m_eq = static_cast<int>(A_eq.rows());
  const auto m_in = static_cast<int>(A_in.rows());
  if (g.size() != n_h_ || (m_eq > 0 && A_eq.cols() != n_h_) || (m_in > 0 && A_in.cols() != n_h_) ||
      b_eq.size() != m_eq || b_in.size() != m_in || m_eq > capacity_.equalities || m_in > capacity_.inequalities) {
    throw std::invalid_argument("DenseQpSolver::solve: sizes inconsistent with H or beyond the capacity");
  }
  n_ = n_h_;
  m_eq_ = m_eq;
  m_in_ = m_in;
  iterations_ = 0;
  warm_kept_ = 0;
  active_count_ = 0;
  const Rows rows{g, A_eq, b_eq, A_in, b_in};
  if (!hessian_ok_) {
    status_ = SolveStatus::NumericalFailure;
    x_.head(n_).setConstant(std::numeric_limits<double>::quiet_NaN());
    mu_.head(m_in_).setZero();
    lambda_.head(m_eq_).setZero();
    objective_ = violation_ = std::numeric_limits<double>::quiet_NaN();
    return status_;
  }
  start(rows, warm_start);
  if (run(rows)) status_ = SolveStatus::Solved;
  finish(rows);
  return status_;
}

void DenseQpSolver::load_normal(const Rows& rows, int constraint) {
  // The >= convention of Goldfarb & Idnani: n^T x >= b. Equalities (constraint < m_eq_) as they
  // are, rows a_i^T x <= b_i as -a_i^T x >= -b_i.
  if (constraint < m_eq_) {
    normal_.head(n_) = rows.A_eq.row(constraint).transpose();
    normal_bound_ = rows.b_eq(constraint);
  } else {
    const int i = constraint - m_eq_;
    normal_.head(n_) = -rows.A_in.row(i).transpose();
    normal_bound_ = -rows.b_in(i);
  }
}

void DenseQpSolver::project_normal() {
  const int free = n_ - q_;
  d_.head(n_).noalias() = J_.topLeftCorner(n_, n_).transpose() * normal_.head(n_);
  z_.head(n_).noalias() = J_.block(0, q_, n_, free) * d_.segment(q_, free);
  r_.head(q_) = d_.head(q_);
  R_.topLeftCorner(q_, q_).triangularView<Eigen::Upper>().solveInPlace(r_.head(q_));
}

bool DenseQpSolver::append_to_factorisation() {
  if (q_ == n_) return false;
  // Rotate d = J^T n into (d_0 .. d_q, 0 ...) by Givens rotations of J's columns q..n-1, which span
  // the complement of the active normals: J^T N keeps its form and J^T H J = I stays.
  auto J = J_.topLeftCorner(n_, n_);
  const double length = d_.head(n_).norm();
  for (int j = n_ - 1; j > q_; --j) {
    if (d_(j) == 0.0) continue;
    Eigen::JacobiRotation<double> G;
    double folded = 0.0;
    G.makeGivens(d_(j - 1), d_(j), &folded);
    J.applyOnTheRight(j - 1, j, G);
    d_(j - 1) = folded;
    d_(j) = 0.0;
  }
  if (!(std::abs(d_(q_)) > kDependence * length)) return false;
  R_.col(q_).head(q_ + 1) = d_.head(q_ + 1);
  ++q_;
  return true;
}

void DenseQpSolver::remove_from_factorisation(int slot) {
  for (int k = slot; k + 1 < q_; ++k) {
    R_.col(k).head(k + 2) = R_.col(k + 1).head(k + 2);
    slot_row_(k) = slot_row_(k + 1);
    u_(k) = u_(k + 1);
  }
  --q_;
  // R is upper Hessenberg from `slot` on: Givens rotations of its rows restore the triangle, the
  // same rotations of J's columns keep J^T N = [R; 0].
  auto J = J_.topLeftCorner(n_, n_);
  for (int j = slot; j < q_; ++j) {
    Eigen::JacobiRotation<double> G;
    double folded = 0.0;
    G.makeGivens(R_(j, j), R_(j + 1, j), &folded);
    R_(j, j) = folded;
    R_(j + 1, j) = 0.0;
    if (j + 1 < q_) R_.middleCols(j + 1, q_ - j - 1).applyOnTheLeft(j, j + 1, G.adjoint());
    J.applyOnTheRight(j, j + 1, G);
  }
}

void DenseQpSolver::minimise_on_active_set(const Rows& rows) {
  // In y = J^-1 x the cost is 1/2 y^T y + (J^T g)^T y and the active constraints read R^T y1 = b_A:
  // y1 = R^-T b_A, y2 = -J2^T g; H x + g = N u gives u = R^-1 (y1 + J1^T g).
  const int free = n_ - q_;
  auto y1 = z_.head(q_);  // scratch
  for (int k = 0; k < q_; ++k) {
    const int row = slot_row_(k);
    y1(k) = k < q_eq_ ? rows.b_eq(row) : -rows.b_in(row);
  }
  const auto R = R_.topLeftCorner(q_, q_).triangularView<Eigen::Upper>();
  R.transpose().solveInPlace(y1);
  w_.head(n_).noalias() = J_.topLeftCorner(n_, n_).transpose() * rows.g;
  x_.head(n_).noalias() = J_.block(0, 0, n_, q_) * y1;
  x_.head(n_).noalias() -= J_.block(0, q_, n_, free) * w_.segment(q_, free);
  u_.head(q_) = y1 + w_.head(q_);
  R.solveInPlace(u_.head(q_));
}

void DenseQpSolver::start(const Rows& rows, std::span<const int> warm_start) {
  J_.topLeftCorner(n_, n_) = J0_.topLeftCorner(n_, n_);
  q_ = 0;
  q_eq_ = 0;
  row_active_.head(m_in_).setZero();
  equality_skipped_.head(m_eq_).setZero();
  inputs_finite_ = rows.g.allFinite() && rows.b_eq.allFinite();
  for (int i = 0; i < m_eq_; ++i) {
    load_normal(rows, i);
    inputs_finite_ = inputs_finite_ && normal_.head(n_).allFinite();
    d_.head(n_).noalias() = J_.topLeftCorner(n_, n_).transpose() * normal_.head(n_);
    if (append_to_factorisation()) {
      slot_row_(q_ - 1) = i;
      ++q_eq_;
    } else {
      equality_skipped_(i) = 1;  // dependent on the earlier ones: checked once x is known
    }
  }
  for (const int row : warm_start) {
    if (row < 0 || row >= m_in_ || row_active_(row)) continue;
    load_normal(rows, m_eq_ + row);
    d_.head(n_).noalias() = J_.topLeftCorner(n_, n_).transpose() * normal_.head(n_);
    if (!append_to_factorisation()) continue;
    slot_row_(q_ - 1) = row;
    row_active_(row) = 1;
    ++warm_kept_;
  }
  // Drop guessed rows until every multiplier is nonnegative: the start is then an S-pair.
  for (;;) {
    minimise_on_active_set(rows);
    int most_negative = -1;
    double least = 0.0;
    for (int k = q_eq_; k < q_; ++k) {
      if (u_(k) < least) least = u_(k), most_negative = k;
    }
    if (most_negative < 0) break;
    row_active_(slot_row_(most_negative)) = 0;
    remove_from_factorisation(most_negative);
    --warm_kept_;
  }
}

bool DenseQpSolver::run(const Rows& rows) {
  const double tolerance = settings_.feasibility_tolerance;
  if (!inputs_finite_) {  // a NaN row of A_in or b_in shows in its slack below
    status_ = SolveStatus::NumericalFailure;
    return false;
  }
  for (int i = 0; i < m_eq_; ++i) {
    // A dependent equality stays satisfied along every later step (their normals are in the span
    // of the kept equalities): it is redundant exactly when it holds now.
    if (equality_skipped_(i) && !(std::abs(rows.A_eq.row(i).dot(x_.head(n_)) - rows.b_eq(i)) <= tolerance)) {
      status_ = x_.head(n_).allFinite() ? SolveStatus::Infeasible : SolveStatus::NumericalFailure;
      return false;
    }
  }
  for (;;) {
    // The most violated row; a NaN anywhere (A_in, b_in, x) shows in its slack.
    auto slack = slack_.head(m_in_);
    slack = rows.b_in;
    slack.noalias() -= rows.A_in * x_.head(n_);
    int p = -1;
    double most_violated = -tolerance;
    for (int i = 0; i < m_in_; ++i) {
      const double s = slack(i);
      if (std::isnan(s)) {
        status_ = SolveStatus::NumericalFailure;
        return false;
      }
      if (!row_active_(i) && s < most_violated) most_violated = s, p = i;
    }
    if (p < 0) {
      if (!x_.head(n_).allFinite()) {
        status_ = SolveStatus::NumericalFailure;
        return false;
      }
      return true;
    }
    // Steps toward satisfying row p: partial steps drop active rows whose multiplier would turn
    // negative, the full step adds p.
    double u_p = 0.0;
    double s_p = most_violated;
    load_normal(rows, m_eq_ + p);
    for (;;) {
      if (iterations_ >= settings_.max_iterations) {
        status_ = SolveStatus::IterationLimit;
        return false;
      }
      project_normal();
      double t1 = kInfinity;  // largest dual step keeping every active row's multiplier >= 0
      int blocking = -1;
      for (int k = q_eq_; k < q_; ++k) {
        if (r_(k) > 0.0 && u_(k) / r_(k) < t1) t1 = u_(k) / r_(k), blocking = k;
      }
      const double free_norm2 = d_.segment(q_, n_ - q_).squaredNorm();  // z^T n
      const bool dependent = !(std::sqrt(free_norm2) > kDependence * d_.head(n_).norm());
      const double t2 = dependent ? kInfinity : -s_p / free_norm2;  // step that satisfies row p
      const double t = std::min(t1, t2);
      if (t == kInfinity) {
        status_ = SolveStatus::Infeasible;  // the dual is unbounded: no x satisfies row p and the active rows
        return false;
      }
      ++iterations_;
      u_.head(q_) -= t * r_.head(q_);
      u_p += t;
      if (!dependent) {
        x_.head(n_) += t * z_.head(n_);
        s_p += t * free_norm2;
      }
      if (t2 <= t1) {
        if (!append_to_factorisation()) {
          status_ = SolveStatus::NumericalFailure;
          return false;
        }
        slot_row_(q_ - 1) = p;
        u_(q_ - 1) = u_p;
        row_active_(p) = 1;
        break;
      }
      row_active_(slot_row_(blocking)) = 0;
      remove_from_factorisation(blocking);
    }
  }
}

void DenseQpSolver::finish(const Rows& rows) {
  auto x = x_.head(n_);
  mu_.head(m_in_).setZero();
  lambda_.head(m_eq_).setZero();
  active_count_ = 0;
  for (int k = 0; k < q_; ++k) {
    // H x + g = N u with N's columns a (equalities) and -a_i (rows): lambda = -u, mu = u.
    if (k < q_eq_) {
      lambda_(slot_row_(k)) = -u_(k);
    } else {
      mu_(slot_row_(k)) = u_(k);
      active_rows_(active_count_++) = slot_row_(k);
    }
  }
  auto slack = slack_.head(m_in_);
  slack = rows.b_in;
  slack.noalias() -= rows.A_in * x;
  double violation = m_in_ > 0 ? std::max(0.0, -slack.minCoeff()) : 0.0;
  double equality_residual = 0.0;
  for (int i = 0; i < m_eq_; ++i) {
    equality_residual = std::max(equality_residual, std::abs(rows.A_eq.row(i).dot(x) - rows.b_eq(i)));
  }
  violation_ = std::max(violation, equality_residual);
  w_.head(n_).noalias() = L_.topLeftCorner(n_, n_).triangularView<Eigen::Lower>().transpose() * x;
  objective_ = 0.5 * w_.head(n_).squaredNorm() + rows.g.dot(x);
  const bool finite =
      x.allFinite() && u_.head(q_).allFinite() && std::isfinite(objective_) && std::isfinite(violation_);
  if (!finite) {
    status_ = SolveStatus::NumericalFailure;
  } else if (status_ == SolveStatus::Solved && equality_residual > settings_.feasibility_tolerance) {
    status_ = SolveStatus::NumericalFailure;  // the equalities lost to rounding: ill-conditioned
  }
}

}  // namespace pedilab

// Primal active-set method over the ZMP-end rows of the relaxed QP (see box_qp.hpp).
#include "baselines/qp/box_qp.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include "baselines/qp/equality_qp.hpp"

namespace pedilab {

namespace {

// A row limit as a working constraint: sign * (a . ends) >= sign * value.
struct Limit {
  int row;
  double sign;   // +1 lower limit, -1 upper limit
  double value;
};

struct WorkingSet {
  std::array<Limit, 2> limits{};
  int count = 0;
  bool has(int row) const {
    for (int k = 0; k < count; ++k) {
      if (limits[static_cast<std::size_t>(k)].row == row) return true;
    }
    return false;
  }
};

const ZmpEndRow& row_of(const ZmpEndConstraints& c, int i) { return c.rows[static_cast<std::size_t>(i)]; }

Limit limit_of(const ZmpEndConstraints& c, int row, BoundSide side) {
  const Range& r = row_of(c, row).range;
  return side == BoundSide::Lower ? Limit{row, 1.0, r.lower} : Limit{row, -1.0, r.upper};
}

double value_of(const ZmpEndConstraints& c, int row, const Eigen::Vector4d& xi) {
  return row_of(c, row).coefficients.dot(xi.head<2>());
}

// Minimiser on the working set: D xi = s and every working limit as an equality. Multipliers
// follow equality_qp.hpp (H (xi - xi_d) = -A^T lambda).
template <int Active>
bool solve_working(const RelaxedProblem& p, const ZmpEndConstraints& c, const WorkingSet& w,
                   Eigen::Vector4d& xi, Eigen::Vector2d& lambda_d, std::array<double, 2>& lambda_w) {
  constexpr int M = 2 + Active;
  Eigen::Matrix<double, M, 4> A = Eigen::Matrix<double, M, 4>::Zero();
  Eigen::Matrix<double, M, 1> b;
  A.template topRows<2>() = p.D;
  b.template head<2>() = p.s;
  for (int k = 0; k < Active; ++k) {
    const Limit& limit = w.limits[static_cast<std::size_t>(k)];
    A.template block<1, 2>(2 + k, 0) = limit.sign * row_of(c, limit.row).coefficients.transpose();
    b(2 + k) = limit.sign * limit.value;
  }
  Eigen::Matrix<double, M, 1> lambda;
  if (!solve_equality_qp<4, M>(p.q.cwiseInverse(), p.xi_desired, A, b, xi, lambda)) return false;
  lambda_d = lambda.template head<2>();
  for (int k = 0; k < Active; ++k) lambda_w[static_cast<std::size_t>(k)] = lambda(2 + k);
  return true;
}

bool solve_working(const RelaxedProblem& p, const ZmpEndConstraints& c, const WorkingSet& w,
                   Eigen::Vector4d& xi, Eigen::Vector2d& lambda_d, std::array<double, 2>& lambda_w) {
  switch (w.count) {
    case 0: return solve_working<0>(p, c, w, xi, lambda_d, lambda_w);
    case 1: return solve_working<1>(p, c, w, xi, lambda_d, lambda_w);
    default: return solve_working<2>(p, c, w, xi, lambda_d, lambda_w);
  }
}

// A row may join the working set only if it is independent of the rows there (in [xZ0, xZT]).
bool independent(const ZmpEndConstraints& c, const WorkingSet& w, int row) {
  if (w.count >= 2) return false;
  if (w.count == 0) return true;
  const Eigen::Vector2d& a = row_of(c, w.limits[0].row).coefficients;
  const Eigen::Vector2d& b = row_of(c, row).coefficients;
  return std::abs(a.x() * b.y() - a.y() * b.x()) > 1e-12 * a.norm() * b.norm();
}

bool rows_hold(const ZmpEndConstraints& c, const Eigen::Vector2d& ends, double slack) {
  for (int i = 0; i < c.count; ++i) {
    const Range& r = row_of(c, i).range;
    const double v = row_of(c, i).coefficients.dot(ends);
    if (v < r.lower - slack || v > r.upper + slack) return false;
  }
  return true;
}

// The ends satisfying every row nearest to the desired ones in the Q^-1 metric (the QP with D
// dropped): the desired ends themselves, a weighted projection onto one row's line, or a vertex
// of two lines, whichever is feasible and cheapest. False if the rows admit no ends.
bool nearest_feasible_ends(const RelaxedProblem& p, const ZmpEndConstraints& c, Eigen::Vector2d& out) {
  const Eigen::Vector2d desired = p.xi_desired.head<2>();
  const Eigen::Vector2d weight = p.q.head<2>().cwiseInverse();
  double best = std::numeric_limits<double>::infinity();
  const auto consider = [&](const Eigen::Vector2d& ends) {
    const double cost = (ends - desired).cwiseAbs2().dot(weight);
    if (cost < best && rows_hold(c, ends, 1e-15)) {
      best = cost;
      out = ends;
    }
  };
  consider(desired);
  for (int i = 0; i < c.count; ++i) {
    const Eigen::Vector2d& a = row_of(c, i).coefficients;
    for (const double value : {row_of(c, i).range.lower, row_of(c, i).range.upper}) {
      const Eigen::Vector2d direction = a.cwiseQuotient(weight);
      consider(desired + direction * (value - a.dot(desired)) / a.dot(direction));
      for (int j = i + 1; j < c.count; ++j) {
        const Eigen::Vector2d& b = row_of(c, j).coefficients;
        const double det = a.x() * b.y() - a.y() * b.x();
        if (std::abs(det) <= 1e-12 * a.norm() * b.norm()) continue;
        for (const double other : {row_of(c, j).range.lower, row_of(c, j).range.upper}) {
          consider({(value * b.y() - a.y() * other) / det, (a.x() * other - value * b.x()) / det});
        }
      }
    }
  }
  return std::isfinite(best);
}

double violation_of(const RelaxedProblem& p, const ZmpEndConstraints& c, const Eigen::Vector4d& xi) {
  double v = constraint_residual(p, xi).cwiseAbs().maxCoeff();
  for (int i = 0; i < c.count; ++i) {
    const Range& r = row_of(c, i).range;
    const double value = value_of(c, i, xi);
    v = std::max({v, r.lower - value, value - r.upper});
  }
  return std::max(v, 0.0);
}

void finish(const RelaxedProblem& p, const ZmpEndConstraints& c, const WorkingSet& w,
            const Eigen::Vector2d& lambda_d, const std::array<double, 2>& lambda_w, BoxQpResult& out) {
  out.nu = -lambda_d;
  out.active.fill(BoundSide::Free);
  out.mu.fill(0.0);
  for (int k = 0; k < w.count; ++k) {
    const Limit& limit = w.limits[static_cast<std::size_t>(k)];
    out.active[static_cast<std::size_t>(limit.row)] = limit.sign > 0.0 ? BoundSide::Lower : BoundSide::Upper;
    out.mu[static_cast<std::size_t>(limit.row)] = -lambda_w[static_cast<std::size_t>(k)];
  }
  out.violation = violation_of(p, c, out.xi);
}

}  // namespace

void solve_box_qp(const RelaxedProblem& p, const ZmpEndConstraints& c, int max_iterations,
                  BoxQpResult& out) {
  WorkingSet w;
  Eigen::Vector2d lambda_d;
  std::array<double, 2> lambda_w{};
  out.iterations = 0;
  out.status = SolveStatus::NumericalFailure;
  // Without rows it is the relaxed QP itself; when that already satisfies them, done.
  if (!solve_working(p, c, w, out.xi, lambda_d, lambda_w)) return;
  if (rows_hold(c, out.xi.head<2>(), 0.0)) {
    out.status = SolveStatus::Solved;
    finish(p, c, w, lambda_d, lambda_w, out);
    return;
  }
  // Feasible start: the nearest feasible ends, the goal state from D xi = s.
  Eigen::Vector2d start;
  if (!nearest_feasible_ends(p, c, start)) {
    out.status = SolveStatus::Infeasible;
    out.violation = violation_of(p, c, out.xi);
    return;
  }
  Eigen::Vector4d xi;
  {
    ZmpEndConstraints fixed;
    fixed.add({1.0, 0.0}, {start(0), start(0)});
    fixed.add({0.0, 1.0}, {start(1), start(1)});
    WorkingSet both;
    both.limits = {Limit{0, 1.0, start(0)}, Limit{1, 1.0, start(1)}};
    both.count = 2;
    if (!solve_working<2>(p, fixed, both, xi, lambda_d, lambda_w)) return;
  }
  for (int i = 0; i < c.count; ++i) {  // the rows the start sits on begin in the working set
    const Range& r = row_of(c, i).range;
    const double v = value_of(c, i, xi);
    const BoundSide side = v <= r.lower + 1e-15   ? BoundSide::Lower
                           : v >= r.upper - 1e-15 ? BoundSide::Upper
                                                  : BoundSide::Free;
    if (side != BoundSide::Free && independent(c, w, i)) {
      w.limits[static_cast<std::size_t>(w.count++)] = limit_of(c, i, side);
    }
  }
  for (out.iterations = 1; out.iterations <= max_iterations; ++out.iterations) {
    Eigen::Vector4d target;
    if (!solve_working(p, c, w, target, lambda_d, lambda_w)) return;
    const Eigen::Vector4d step = target - xi;
    // Longest feasible step toward the working-set minimiser; the row limit that blocks it. Two
    // working rows fix both ends, so no other row can block (a rounding-level rate must not).
    double alpha = 1.0;
    int blocking = -1;
    BoundSide blocking_side = BoundSide::Free;
    for (int i = 0; i < c.count && w.count < 2; ++i) {
      if (w.has(i)) continue;
      const double rate = row_of(c, i).coefficients.dot(step.head<2>());
      if (rate == 0.0) continue;
      const Range& r = row_of(c, i).range;
      const double reach = std::max(0.0, ((rate < 0.0 ? r.lower : r.upper) - value_of(c, i, xi)) / rate);
      if (reach < alpha) {
        alpha = reach;
        blocking = i;
        blocking_side = rate < 0.0 ? BoundSide::Lower : BoundSide::Upper;
      }
    }
    if (blocking >= 0) {
      if (!independent(c, w, blocking)) return;  // degenerate rows: reported, never guessed
      xi += alpha * step;
      w.limits[static_cast<std::size_t>(w.count++)] = limit_of(c, blocking, blocking_side);
      continue;
    }
    xi = target;
    // At the working-set minimiser: optimal unless a working limit pulls inward (mu < 0).
    const double scale = 1.0 + (xi - p.xi_desired).cwiseQuotient(p.q).cwiseAbs().maxCoeff();
    int most_negative = -1;
    double most_negative_mu = -1e-12 * scale;
    for (int k = 0; k < w.count; ++k) {
      const double mu = -lambda_w[static_cast<std::size_t>(k)];
      if (mu < most_negative_mu) {
        most_negative_mu = mu;
        most_negative = k;
      }
    }
    if (most_negative < 0) {
      out.xi = xi;
      out.status = SolveStatus::Solved;
      finish(p, c, w, lambda_d, lambda_w, out);
      return;
    }
    w.limits[static_cast<std::size_t>(most_negative)] = w.limits[static_cast<std::size_t>(w.count - 1)];
    --w.count;
  }
  out.iterations = max_iterations;
  out.xi = xi;
  out.status = SolveStatus::IterationLimit;
  finish(p, c, w, lambda_d, lambda_w, out);
}

}  // namespace pedilab

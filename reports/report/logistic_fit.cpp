#include "reports/report/logistic_fit.hpp"

#include <cmath>
#include <stdexcept>

#include <Eigen/Cholesky>

namespace pedilab {

namespace {

// The Firth-penalised log-likelihood: sum log p(y) + 1/2 log det(X'WX).
double penalised_log_likelihood(const Eigen::MatrixXd& x, const std::vector<bool>& y, const Eigen::VectorXd& b) {
  const Eigen::VectorXd eta = x * b;
  double l = 0.0;
  Eigen::VectorXd w(eta.size());
  for (Eigen::Index i = 0; i < eta.size(); ++i) {
    // log sigma(eta) and log (1 - sigma(eta)), stable for large |eta|
    const double log_p = -std::log1p(std::exp(-std::abs(eta(i)))) + std::min(eta(i), 0.0);
    const double log_q = log_p - eta(i);
    l += y[static_cast<std::size_t>(i)] ? log_p : log_q;
    w(i) = std::exp(log_p + log_q);
  }
  const Eigen::LDLT<Eigen::MatrixXd> info((x.transpose() * w.asDiagonal() * x).eval());
  return l + 0.5 * info.vectorD().array().abs().log().sum();
}

}  // namespace

LogisticFit fit_logistic_firth(const Eigen::MatrixXd& x, const std::vector<bool>& y, int max_iterations,
                               double tolerance) {
  if (static_cast<std::size_t>(x.rows()) != y.size()) throw std::invalid_argument("logistic fit: rows and outcomes differ");
  if (x.rows() < x.cols()) throw std::invalid_argument("logistic fit: fewer observations than coefficients");
  LogisticFit fit;
  fit.coefficients = Eigen::VectorXd::Zero(x.cols());
  for (fit.iterations = 1; fit.iterations <= max_iterations; ++fit.iterations) {
    const Eigen::VectorXd p = (1.0 + (-(x * fit.coefficients).array()).exp()).inverse().matrix();
    const Eigen::VectorXd w = (p.array() * (1.0 - p.array())).matrix();
    const Eigen::MatrixXd info = x.transpose() * w.asDiagonal() * x;
    const Eigen::LDLT<Eigen::MatrixXd> solve(info);
    // The hat matrix's diagonal h_i = w_i x_i' (X'WX)^-1 x_i: Firth's correction h_i (1/2 - p_i).
    const Eigen::MatrixXd inv_xt = solve.solve(x.transpose());
    Eigen::VectorXd score = Eigen::VectorXd::Zero(x.cols());
    for (Eigen::Index i = 0; i < x.rows(); ++i) {
      const double h = w(i) * x.row(i).dot(inv_xt.col(i));
      const double yi = y[static_cast<std::size_t>(i)] ? 1.0 : 0.0;
      score += x.row(i).transpose() * (yi - p(i) + h * (0.5 - p(i)));
    }
    Eigen::VectorXd step = solve.solve(score);
    // Halve the step until the penalised likelihood does not fall (Heinze & Schemper's safeguard).
    const double before = penalised_log_likelihood(x, y, fit.coefficients);
    for (int halving = 0; halving < 30 && penalised_log_likelihood(x, y, fit.coefficients + step) < before; ++halving) {
      step *= 0.5;
    }
    fit.coefficients += step;
    if (!fit.coefficients.allFinite()) return fit;  // not converged
    if (step.lpNorm<Eigen::Infinity>() < tolerance) {
      fit.converged = true;
      return fit;
    }
  }
  fit.iterations = max_iterations;
  return fit;
}

}  // namespace pedilab

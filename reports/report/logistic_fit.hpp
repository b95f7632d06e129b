#pragma once
// Logistic regression of a binary outcome, P(y = 1 | x) = 1 / (1 + exp(-x'b)), by Firth's
// penalised likelihood (Firth 1993, Biometrika 80(1); Heinze & Schemper 2002): Newton steps on the
// score with the Jeffreys-prior correction, so that small or separable samples (every fall at a
// larger push than every survival) still give finite, less biased coefficients.

#include <vector>

#include <Eigen/Core>

namespace pedilab {

struct LogisticFit {
  Eigen::VectorXd coefficients;  // one per column of the design
  bool converged = false;        // the score's step fell below the tolerance
  int iterations = 0;
};

// `design`: one row per observation (the first column of ones for an intercept); `outcome`: one
// per row. Throws std::invalid_argument on mismatched sizes or fewer rows than columns.
LogisticFit fit_logistic_firth(const Eigen::MatrixXd& design, const std::vector<bool>& outcome, int max_iterations = 100,
                               double tolerance = 1e-9);

}  // namespace pedilab

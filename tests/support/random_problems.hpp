#pragma once
// Reproducible random interval problems over the range the planners meet (w T up to ~7, so that
// the unstable mode e^{wT} does not swamp an RK4 reference).

#include <cmath>
#include <random>

#include "core/lipm/axis_types.hpp"

namespace pedilab::test {

class ProblemGenerator {
 public:
  explicit ProblemGenerator(unsigned seed) : rng_(seed) {}

  IntervalProblem next(double beta) {
    IntervalProblem p;
    p.omega = uniform(3.0, 8.0);
    p.T = uniform(0.3, 0.9);
    p.beta = beta;
    p.initial = {uniform(-0.1, 0.1), uniform(-0.5, 0.5)};
    p.desired = {uniform(-0.1, 0.1), uniform(-0.1, 0.1), uniform(-0.1, 0.1), uniform(-0.5, 0.5)};
    p.weights = {log_uniform(), log_uniform(), log_uniform(), log_uniform()};
    return p;
  }
  IntervalProblem next() { return next(uniform(0.2, 3.0)); }

  double uniform(double lo, double hi) { return std::uniform_real_distribution<double>(lo, hi)(rng_); }
  double log_uniform() { return std::pow(10.0, uniform(-2.0, 2.0)); }

 private:
  std::mt19937_64 rng_;
};

}  // namespace pedilab::test

// The push capacity from randomised trials: Firth's logistic fit recovers a known model from a
// large sample and stays finite on separable data; the 50 % fall impulse per direction comes out
// where the model puts it, its bootstrap interval covers it, and the cases it cannot answer say so.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <random>
#include <vector>

#include "reports/report/logistic_fit.hpp"
#include "reports/robustness/trial_capacity.hpp"

namespace pedilab {
namespace {

// Trials from P(fall) = sigma(-6 + 2.5 J + 1.0 cos t): J50 = (6 - cos t) / 2.5, least at t = 0 (2.0
// N s), largest at 180 deg (2.8 N s).
struct Trials {
  std::vector<double> impulse, direction;
  std::vector<bool> fell;
};

Trials drawn_trials(int n, std::uint64_t seed) {
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> j(0.0, 5.0), d(0.0, 360.0), u(0.0, 1.0);
  Trials t;
  for (int i = 0; i < n; ++i) {
    t.impulse.push_back(j(rng));
    t.direction.push_back(d(rng));
    const double eta = -6.0 + 2.5 * t.impulse.back() + std::cos(t.direction.back() * std::numbers::pi / 180.0);
    t.fell.push_back(u(rng) < 1.0 / (1.0 + std::exp(-eta)));
  }
  return t;
}

double true_j50(double direction_deg) { return (6.0 - std::cos(direction_deg * std::numbers::pi / 180.0)) / 2.5; }

TEST(LogisticFirth, RecoversAKnownModelFromALargeSample) {
  const Trials t = drawn_trials(20000, 3);
  Eigen::MatrixXd x(static_cast<Eigen::Index>(t.fell.size()), 3);
  for (std::size_t i = 0; i < t.fell.size(); ++i) {
    x.row(static_cast<Eigen::Index>(i)) << 1.0, t.impulse[i], std::cos(t.direction[i] * std::numbers::pi / 180.0);
  }
  const LogisticFit fit = fit_logistic_firth(x, t.fell);
  ASSERT_TRUE(fit.converged);
  // Standard errors at n = 20000 are about 0.1, 0.04, 0.04: five of them as the tolerance.
  EXPECT_NEAR(fit.coefficients(0), -6.0, 0.5);
  EXPECT_NEAR(fit.coefficients(1), 2.5, 0.2);
  EXPECT_NEAR(fit.coefficients(2), 1.0, 0.2);
}

TEST(LogisticFirth, StaysFiniteWhereMaximumLikelihoodDiverges) {
  // Every fall at a larger push than every survival: the ML slope is infinite, Firth's is not.
  Eigen::MatrixXd x(8, 2);
  x << 1, 0.5, 1, 1.0, 1, 1.5, 1, 2.0, 1, 2.5, 1, 3.0, 1, 3.5, 1, 4.0;
  const std::vector<bool> fell{false, false, false, false, true, true, true, true};
  const LogisticFit fit = fit_logistic_firth(x, fell);
  ASSERT_TRUE(fit.converged);
  EXPECT_TRUE(fit.coefficients.allFinite());
  EXPECT_GT(fit.coefficients(1), 0.0);
  EXPECT_NEAR(-fit.coefficients(0) / fit.coefficients(1), 2.25, 0.05);  // between the last survival and the first fall
}

TEST(TrialCapacity, FindsTheHalfFallImpulsePerDirectionWithAnIntervalThatCoversIt) {
  const Trials t = drawn_trials(1000, 11);
  const TrialCapacity c = trial_capacity(t.impulse, t.direction, t.fell);
  ASSERT_TRUE(c.unavailable.empty()) << c.unavailable;
  // Any direction: the directions drawn uniformly, cos t averages out: about 6 / 2.5.
  EXPECT_NEAR(c.any_direction.j50, 2.4, 0.2);
  EXPECT_LE(c.any_direction.low, c.any_direction.j50);
  EXPECT_GE(c.any_direction.high, c.any_direction.j50);
  ASSERT_TRUE(c.by_direction);
  const DirectionalCapacity& d = *c.by_direction;
  ASSERT_EQ(d.direction_deg.size(), 8u);
  for (std::size_t k = 0; k < d.direction_deg.size(); ++k) {
    SCOPED_TRACE(d.direction_deg[k]);
    EXPECT_NEAR(d.impulse[k].j50, true_j50(d.direction_deg[k]), 0.2);
    EXPECT_LE(d.impulse[k].low, d.impulse[k].j50);
    EXPECT_GE(d.impulse[k].high, d.impulse[k].j50);
    EXPECT_LT(d.impulse[k].high - d.impulse[k].low, 0.8);  // 1000 trials pin it down
  }
  EXPECT_NEAR(d.least.j50, 2.0, 0.2);
  EXPECT_DOUBLE_EQ(d.least_direction_deg, 0.0);
  EXPECT_LE(d.least.low, d.least.j50);
  EXPECT_GE(d.least.high, d.least.j50);
}

TEST(TrialCapacity, FitsNoDirectionsWithFewTrials) {
  const Trials t = drawn_trials(60, 2);
  const TrialCapacity c = trial_capacity(t.impulse, t.direction, t.fell);
  ASSERT_TRUE(c.unavailable.empty()) << c.unavailable;
  EXPECT_FALSE(c.by_direction);
  EXPECT_GT(c.any_direction.j50, 0.0);
}

TEST(TrialCapacity, SaysWhyWhenTheTrialsCannotAnswer) {
  const Trials t = drawn_trials(100, 5);
  const std::vector<bool> none(t.fell.size(), false), all(t.fell.size(), true);
  EXPECT_EQ(trial_capacity(t.impulse, t.direction, none).unavailable, "no trial fell");
  EXPECT_EQ(trial_capacity(t.impulse, t.direction, all).unavailable, "every trial fell");
  const std::vector<double> few(t.impulse.begin(), t.impulse.begin() + 10);
  const std::vector<double> few_d(t.direction.begin(), t.direction.begin() + 10);
  const std::vector<bool> few_f(t.fell.begin(), t.fell.begin() + 10);
  EXPECT_NE(trial_capacity(few, few_d, few_f).unavailable.find("too few trials"), std::string::npos);
}

TEST(TrialCapacity, ResamplesAlikeForTheSameTrials) {
  const Trials t = drawn_trials(300, 9);
  const TrialCapacity a = trial_capacity(t.impulse, t.direction, t.fell);
  const TrialCapacity b = trial_capacity(t.impulse, t.direction, t.fell);
  EXPECT_EQ(a.any_direction.low, b.any_direction.low);
  EXPECT_EQ(a.any_direction.high, b.any_direction.high);
}

}  // namespace
}  // namespace pedilab

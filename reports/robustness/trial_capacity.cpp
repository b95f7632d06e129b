#include "reports/robustness/trial_capacity.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>
#include <random>

#include <Eigen/Core>

#include "reports/report/logistic_fit.hpp"

namespace pedilab {

namespace {

constexpr double kInfinity = std::numeric_limits<double>::infinity();

// The design row of a trial: [1, J] pooled, [1, J, cos t, sin t] per direction.
Eigen::RowVectorXd features(double impulse, double direction_deg, bool directional) {
  Eigen::RowVectorXd row(directional ? 4 : 2);
  row(0) = 1.0;
  row(1) = impulse;
  if (directional) {
    const double t = direction_deg * std::numbers::pi / 180.0;
    row(2) = std::cos(t);
    row(3) = std::sin(t);
  }
  return row;
}

// J50 at each of `directions` (one value, pooled, when empty) for the trials `rows` (indices), or
// none if the fit did not converge; infinite where falls do not rise with the impulse.
std::optional<std::vector<double>> fit_j50(const std::vector<double>& impulse, const std::vector<double>& direction,
                                           const std::vector<bool>& fell, const std::vector<std::size_t>& rows,
                                           const std::vector<double>& directions) {
  const bool directional = !directions.empty();
  Eigen::MatrixXd x(static_cast<Eigen::Index>(rows.size()), directional ? 4 : 2);
  std::vector<bool> y;
  for (std::size_t i = 0; i < rows.size(); ++i) {
    x.row(static_cast<Eigen::Index>(i)) = features(impulse[rows[i]], direction[rows[i]], directional);
    y.push_back(fell[rows[i]]);
  }
  const LogisticFit fit = fit_logistic_firth(x, y);
  if (!fit.converged) return std::nullopt;
  const Eigen::VectorXd& b = fit.coefficients;
  std::vector<double> out;
  for (double d : directional ? directions : std::vector<double>{0.0}) {
    out.push_back(b(1) > 0.0 ? -features(0.0, d, directional).transpose().dot(b) / b(1) : kInfinity);
  }
  return out;
}

double percentile(std::vector<double> v, double q) {
  std::sort(v.begin(), v.end());
  const double at = q * static_cast<double>(v.size() - 1);
  const auto lo = static_cast<std::size_t>(std::floor(at));
  const auto hi = std::min(lo + 1, v.size() - 1);
  if (std::isinf(v[lo]) || std::isinf(v[hi])) return v[hi];
  return v[lo] + (at - static_cast<double>(lo)) * (v[hi] - v[lo]);
}

// The point estimates and, per estimate, the bootstrap's values (a failed refit: never 50 %).
struct Bootstrapped {
  std::vector<double> point;
  std::vector<std::vector<double>> resampled;  // per estimate
};

std::optional<Bootstrapped> bootstrap(const std::vector<double>& impulse, const std::vector<double>& direction,
                                      const std::vector<bool>& fell, const std::vector<double>& directions,
                                      int resamples, std::uint64_t seed) {
  const std::size_t n = fell.size();
  std::vector<std::size_t> rows(n);
  for (std::size_t i = 0; i < n; ++i) rows[i] = i;
  std::optional<std::vector<double>> point = fit_j50(impulse, direction, fell, rows, directions);
  if (!point) return std::nullopt;
  Bootstrapped out{*point, std::vector<std::vector<double>>(point->size())};
  std::mt19937_64 rng(seed ^ (0x9e3779b97f4a7c15ULL * n));
  std::uniform_int_distribution<std::size_t> pick(0, n - 1);
  for (int r = 0; r < resamples; ++r) {
    for (std::size_t& row : rows) row = pick(rng);
    const std::optional<std::vector<double>> j = fit_j50(impulse, direction, fell, rows, directions);
    for (std::size_t e = 0; e < out.point.size(); ++e) out.resampled[e].push_back(j ? (*j)[e] : kInfinity);
  }
  return out;
}

HalfFallImpulse interval(double point, const std::vector<double>& resampled) {
  return {point, percentile(resampled, 0.025), percentile(resampled, 0.975)};
}

}  // namespace

TrialCapacity trial_capacity(const std::vector<double>& impulse, const std::vector<double>& direction_deg,
                             const std::vector<bool>& fell, int resamples, std::uint64_t seed) {
  TrialCapacity c;
  const std::size_t n = fell.size();
  const auto falls = static_cast<std::size_t>(std::count(fell.begin(), fell.end(), true));
  if (n < static_cast<std::size_t>(kTrialsForAnyDirection)) {
    c.unavailable = "too few trials (" + std::to_string(n) + "; " + std::to_string(kTrialsForAnyDirection) + " wanted)";
  } else if (falls == 0) {
    c.unavailable = "no trial fell";
  } else if (falls == n) {
    c.unavailable = "every trial fell";
  }
  if (!c.unavailable.empty()) return c;
  const std::optional<Bootstrapped> pooled = bootstrap(impulse, direction_deg, fell, {}, resamples, seed);
  if (!pooled) {
    c.unavailable = "the logistic fit did not converge";
    return c;
  }
  if (std::isinf(pooled->point[0])) {
    c.unavailable = "falls do not rise with the impulse";
    return c;
  }
  c.any_direction = interval(pooled->point[0], pooled->resampled[0]);
  if (n < static_cast<std::size_t>(kTrialsPerDirectionModel)) return c;
  DirectionalCapacity d;
  for (int k = 0; k < kTrialCapacityDirections; ++k) d.direction_deg.push_back(360.0 * k / kTrialCapacityDirections);
  const std::optional<Bootstrapped> directional = bootstrap(impulse, direction_deg, fell, d.direction_deg, resamples, seed);
  if (!directional) return c;
  std::vector<double> least_of(static_cast<std::size_t>(resamples), kInfinity);
  for (std::size_t e = 0; e < d.direction_deg.size(); ++e) {
    d.impulse.push_back(interval(directional->point[e], directional->resampled[e]));
    for (std::size_t r = 0; r < least_of.size(); ++r) least_of[r] = std::min(least_of[r], directional->resampled[e][r]);
  }
  const auto least = std::min_element(directional->point.begin(), directional->point.end());
  d.least = interval(*least, least_of);
  d.least_direction_deg = d.direction_deg[static_cast<std::size_t>(least - directional->point.begin())];
  c.by_direction = std::move(d);
  return c;
}

}  // namespace pedilab

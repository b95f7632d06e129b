#include "reports/report/mean_interval.hpp"

#include <cmath>
#include <limits>
#include <numbers>
#include <stdexcept>
#include <vector>

namespace pedilab {

namespace {

// P(|T| < t) for Student's t with df degrees of freedom (A&S 26.7.3, 26.7.4): a finite sum in
// cos(theta), theta = atan(t / sqrt(df)).
double two_sided_probability(double t, int df) {
  const double theta = std::atan(t / std::sqrt(static_cast<double>(df)));
  const double c2 = std::cos(theta) * std::cos(theta), s = std::sin(theta);
  if (df % 2 == 0) {
    double term = 1.0, sum = 1.0;
    for (int k = 2; k <= df - 2; k += 2) {
      term *= c2 * (k - 1) / k;
      sum += term;
    }
    return s * sum;
  }
  double sum = 0.0;
  if (df > 1) {
    double term = std::cos(theta);
    sum = term;
    for (int k = 3; k <= df - 2; k += 2) {
      term *= c2 * (k - 1) / k;
      sum += term;
    }
  }
  return 2.0 / std::numbers::pi * (theta + s * sum);
}

}  // namespace

double student_t_quantile(double confidence, int df) {
  if (df < 1 || !(confidence > 0.0 && confidence < 1.0)) {
    throw std::invalid_argument("student_t_quantile: needs df >= 1 and 0 < confidence < 1");
  }
  double lo = 0.0, hi = 1.0;
  while (two_sided_probability(hi, df) < confidence) hi *= 2.0;  // 0.9999 at df 1 needs hi ~ 6400
  for (int i = 0; i < 200 && hi - lo > 1e-14 * hi; ++i) {
    const double mid = 0.5 * (lo + hi);
    (two_sided_probability(mid, df) < confidence ? lo : hi) = mid;
  }
  return 0.5 * (lo + hi);
}

double student_t_p_value(double t, int df) {
  if (df < 1) throw std::invalid_argument("student_t_p_value: needs df >= 1");
  return 1.0 - two_sided_probability(std::abs(t), df);
}

double paired_t_test_p(std::span<const double> a, std::span<const double> b) {
  if (a.size() != b.size() || a.size() < 2) throw std::invalid_argument("paired_t_test_p: needs two or more pairs");
  std::vector<double> d(a.size());
  for (std::size_t i = 0; i < a.size(); ++i) d[i] = a[i] - b[i];
  const MeanInterval m = mean_interval(d);
  double squares = 0.0;
  for (double v : d) squares += (v - m.mean) * (v - m.mean);
  const double se = std::sqrt(squares / static_cast<double>(d.size() - 1) / static_cast<double>(d.size()));
  if (!(se > 0.0)) return m.mean == 0.0 ? 1.0 : 0.0;
  return student_t_p_value(m.mean / se, static_cast<int>(d.size()) - 1);
}

MeanInterval mean_interval(std::span<const double> values, double confidence) {
  constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
  MeanInterval m;
  m.count = static_cast<int>(values.size());
  m.mean = m.low = m.high = kNaN;
  if (values.empty()) return m;
  double sum = 0.0;
  for (double v : values) sum += v;
  m.mean = sum / m.count;
  if (m.count < 2) return m;
  double squares = 0.0;
  for (double v : values) squares += (v - m.mean) * (v - m.mean);
  const double half = student_t_quantile(confidence, m.count - 1) * std::sqrt(squares / (m.count - 1) / m.count);
  m.low = m.mean - half;
  m.high = m.mean + half;
  return m;
}

}  // namespace pedilab

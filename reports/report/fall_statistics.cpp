#include "reports/report/fall_statistics.hpp"

#include <algorithm>
#include <cmath>

namespace pedilab {

std::pair<double, double> wilson_interval(int successes, int trials, double z) {
  if (trials <= 0) return {0.0, 1.0};
  const double n = trials, p = successes / n, z2 = z * z;
  const double centre = (p + z2 / (2 * n)) / (1 + z2 / n);
  const double half = z / (1 + z2 / n) * std::sqrt(p * (1 - p) / n + z2 / (4 * n * n));
  // The interval's ends at 0 or n successes are exactly 0 and 1 (rounding would leave 1e-18).
  return {successes == 0 ? 0.0 : std::max(0.0, centre - half), successes == trials ? 1.0 : std::min(1.0, centre + half)};
}

double mcnemar_exact_p(int a_only, int b_only) {
  const int n = a_only + b_only;
  if (n == 0) return 1.0;
  const int k = std::min(a_only, b_only);
  // 2 P(X <= k), X ~ Binomial(n, 1/2): exact binomial coefficients while 2^-n is representable,
  // in logs beyond.
  double tail = 0.0;
  if (n <= 1000) {
    double coefficient = 1.0;
    for (int i = 0; i <= k; ++i) {
      if (i > 0) coefficient = coefficient * (n - i + 1) / i;
      tail += coefficient;
    }
    tail = std::ldexp(tail, -n);
  } else {
    for (int i = 0; i <= k; ++i) {
      tail += std::exp(std::lgamma(n + 1.0) - std::lgamma(i + 1.0) - std::lgamma(n - i + 1.0) - n * std::log(2.0));
    }
  }
  return std::min(1.0, 2.0 * tail);
}

std::vector<double> holm_adjusted(const std::vector<double>& p) {
  std::vector<std::size_t> order(p.size());
  for (std::size_t i = 0; i < order.size(); ++i) order[i] = i;
  std::stable_sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) { return p[a] < p[b]; });
  std::vector<double> adjusted(p.size());
  double running = 0.0;  // the adjusted values never decrease along the sorted order
  for (std::size_t rank = 0; rank < order.size(); ++rank) {
    const double scaled = static_cast<double>(order.size() - rank) * p[order[rank]];
    running = std::max(running, std::min(1.0, scaled));
    adjusted[order[rank]] = running;
  }
  return adjusted;
}

}  // namespace pedilab

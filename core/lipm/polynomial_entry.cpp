// First entry of a cubic into a range: monotone stretches between the turning points, the
// crossing of the nearer bound bracketed and closed by the Illinois (modified regula falsi) method.
#include "core/lipm/polynomial_entry.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace pedilab {

namespace {

double value(const std::array<double, 4>& c, double t) { return c[0] + t * (c[1] + t * (c[2] + t * c[3])); }

// The roots of p' = c1 + 2 c2 t + 3 c3 t^2 strictly inside (0, length), ascending; returns their
// count. A double root does not reverse the direction and is left out.
int turning_points(const std::array<double, 4>& c, double length, std::array<double, 2>& out) {
  const double a = 3.0 * c[3];
  const double b = 2.0 * c[2];
  const double k = c[1];
  std::array<double, 2> roots{};
  int n = 0;
  if (a == 0.0) {
    if (b != 0.0) roots[n++] = -k / b;
  } else {
    const double discriminant = b * b - 4.0 * a * k;
    if (discriminant > 0.0) {
      // The cancellation-free pair of roots q / a and k / q.
      const double q = -0.5 * (b + std::copysign(std::sqrt(discriminant), b));
      roots[n++] = q / a;
      if (q != 0.0) roots[n++] = k / q;
    }
  }
  if (n == 2 && roots[1] < roots[0]) std::swap(roots[0], roots[1]);
  int inside = 0;
  for (int i = 0; i < n; ++i) {
    if (roots[static_cast<std::size_t>(i)] > 0.0 && roots[static_cast<std::size_t>(i)] < length) {
      out[static_cast<std::size_t>(inside++)] = roots[static_cast<std::size_t>(i)];
    }
  }
  return inside;
}

// On [lo, hi], where p is monotone and p(lo) lies outside `range`: the first point inside.
std::optional<double> monotone_entry(const std::array<double, 4>& c, double lo, double hi, const Range& range) {
  const double start = value(c, lo);
  // g = signed distance past the bound nearer the start: g(lo) < 0, and p enters where g >= 0.
  const bool from_below = start < range.lower;
  const double bound = from_below ? range.lower : range.upper;
  const auto g = [&](double t) { return from_below ? value(c, t) - bound : bound - value(c, t); };
  double a = lo, b = hi;
  double ga = g(a), gb = g(b);
  if (!(gb >= 0.0)) return std::nullopt;  // never reaches the bound (NaN coefficients too)
  int retained = 0;  // which end the last two steps kept (-1: a, +1: b): Illinois halves its value
  constexpr double kEpsilon = std::numeric_limits<double>::epsilon();
  for (int iteration = 0; iteration < 200 && gb != 0.0; ++iteration) {
    double t = (a * gb - b * ga) / (gb - ga);
    if (!(t > a && t < b)) t = 0.5 * (a + b);
    if (!(t > a && t < b)) break;  // a and b adjacent doubles
    const double gt = g(t);
    if (gt >= 0.0) {
      b = t, gb = gt;
      if (retained == -1) ga *= 0.5;
      retained = -1;
    } else {
      a = t, ga = gt;
      if (retained == 1) gb *= 0.5;
      retained = 1;
    }
    if (b - a <= 4.0 * kEpsilon * std::max(std::abs(a), std::abs(b))) break;
  }
  // p(b) is at or past the bound; inside unless the range is narrower than p's rounding there.
  if (range.contains(value(c, b))) return b;
  return std::nullopt;
}

}  // namespace

std::optional<double> polynomial_first_entry(const std::array<double, 4>& c, double length, const Range& range) {
  if (range.contains(value(c, 0.0))) return 0.0;
  std::array<double, 2> turns{};
  const int n = turning_points(c, length, turns);
  double lo = 0.0;
  for (int i = 0; i <= n; ++i) {
    const double hi = i < n ? turns[static_cast<std::size_t>(i)] : length;
    if (range.contains(value(c, lo))) return lo;  // touched at a turning point
    if (auto entry = monotone_entry(c, lo, hi, range)) return entry;
    lo = hi;
  }
  return std::nullopt;
}

}  // namespace pedilab

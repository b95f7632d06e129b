#pragma once
// One-dimensional tools of the exact LIPM metrics: a bracketed root, a bracketed extremum and
// 5-point Gauss-Legendre quadrature. Header-only templates (the callables are small lambdas).

#include <algorithm>
#include <array>
#include <cmath>

namespace pedilab {

// The boundary of {t : f(t) < 0} inside [a, b], given that exactly one of f(a) < 0, f(b) < 0
// holds: bisection of that predicate until the bracket stops shrinking (about 1e-16 relative).
template <class F>
double bracketed_crossing(F&& f, double a, double b) {
  const bool a_outside = f(a) < 0.0;
  for (int i = 0; i < 200; ++i) {
    const double mid = 0.5 * (a + b);
    if (mid <= a || mid >= b) break;
    ((f(mid) < 0.0) == a_outside ? a : b) = mid;
  }
  return 0.5 * (a + b);
}

struct Extremum {
  double t = 0.0;
  double value = 0.0;
};

// The minimum of f on [a, b] by golden-section search, for f unimodal there (the grid around a
// strict local minimum of its samples): 60 steps, 1e-12 of the bracket (or rounding, if the
// bracket is that narrow already).
template <class F>
Extremum golden_section_minimum(F&& f, double a, double b) {
  constexpr double kInverseGolden = 0.6180339887498949;  // (sqrt(5) - 1) / 2
  double c = b - kInverseGolden * (b - a), d = a + kInverseGolden * (b - a);
  double fc = f(c), fd = f(d);
  for (int i = 0; i < 60 && c < d; ++i) {
    if (fc <= fd) {
      b = d;
      d = c;
      fd = fc;
      c = b - kInverseGolden * (b - a);
      fc = f(c);
    } else {
      a = c;
      c = d;
      fc = fd;
      d = a + kInverseGolden * (b - a);
      fd = f(d);
    }
  }
  return fc <= fd ? Extremum{c, fc} : Extremum{d, fd};
}

// Integral of f over [a, b] by the 5-point Gauss-Legendre rule (exact for polynomials of degree 9).
template <class F>
double gauss_legendre5(F&& f, double a, double b) {
  static constexpr std::array<double, 5> kNodes{0.0, -0.5384693101056831, 0.5384693101056831, -0.9061798459386640,
                                                0.9061798459386640};
  static constexpr std::array<double, 5> kWeights{0.5688888888888889, 0.4786286704993665, 0.4786286704993665,
                                                  0.2369268850561891, 0.2369268850561891};
  const double half = 0.5 * (b - a), mid = 0.5 * (a + b);
  double sum = 0.0;
  for (std::size_t i = 0; i < kNodes.size(); ++i) sum += kWeights[i] * f(mid + half * kNodes[i]);
  return half * sum;
}

// gauss_legendre5 on equal cells no longer than `max_cell`.
template <class F>
double composite_gauss_legendre5(F&& f, double a, double b, double max_cell) {
  if (!(b > a)) return 0.0;
  const int cells = std::max(1, static_cast<int>(std::ceil((b - a) / max_cell - 1e-9)));
  const double h = (b - a) / cells;
  double sum = 0.0;
  for (int i = 0; i < cells; ++i) sum += gauss_legendre5(f, a + i * h, i + 1 == cells ? b : a + (i + 1) * h);
  return sum;
}

}  // namespace pedilab

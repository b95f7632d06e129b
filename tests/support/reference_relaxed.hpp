#pragma once
// An independent reference for the relaxed problem, in long double: C built from the general
// solution (beta != 1 unless beta is exactly 1), inverted by full-pivot LU (not the block formula
// of core/), then (21) and (22). Used as the golden answer for every interval solver.

#include <Eigen/Dense>

#include "core/lipm/axis_types.hpp"

namespace pedilab::test {

struct ReferenceSolution {
  long double xZ0, xZT, xGT, vT, C1, C2;
};

inline ReferenceSolution reference_solve(const IntervalProblem& p) {
  using Real = long double;
  using M4 = Eigen::Matrix<Real, 4, 4>;
  using V4 = Eigen::Matrix<Real, 4, 1>;
  const Real w = p.omega, T = p.T, beta = p.beta;
  const Real L = std::exp(w * T);
  M4 C;
  if (p.beta == 1.0) {
    const Real e = std::exp(-w * T), s = w * T;
    C << 1, 1, 0, 1,
         1, -1, Real(0.5), Real(-0.5),
         L, 1 / L, s * e / 2, 1 - s * e / 2,
         L, -1 / L, (1 - s) * e / 2, -(1 - s) * e / 2;
  } else {
    const Real b = beta * beta - 1, E = std::exp(-beta * w * T);
    C << 1, 1, -1 / b, 1 + 1 / b,
         1, -1, beta / b, -beta / b,
         L, 1 / L, -E / b, 1 + E / b,
         L, -1 / L, beta * E / b, -beta * E / b;
  }
  const M4 Ci = C.fullPivLu().inverse();
  Eigen::Matrix<Real, 2, 4> D;
  D << 1, 0, -Ci(2, 2), -Ci(2, 3), 0, 1, -Ci(3, 2), -Ci(3, 3);
  Eigen::Matrix<Real, 2, 1> init(Real(p.initial.position), Real(p.initial.velocity) / w);
  const Eigen::Matrix<Real, 2, 1> s = Ci.template block<2, 2>(2, 0) * init;
  V4 xd(Real(p.desired.zmp_start), Real(p.desired.zmp_end), Real(p.desired.com_end),
        Real(p.desired.velocity_end) / w);
  V4 q(Real(p.weights.q1), Real(p.weights.q2), Real(p.weights.q3), Real(p.weights.q4));
  const Eigen::Matrix<Real, 4, 2> QDt = q.asDiagonal() * D.transpose();
  const Eigen::Matrix<Real, 2, 2> DQDt = D * QDt;
  const V4 xi = xd - QDt * DQDt.inverse() * (D * xd - s);
  V4 state(init(0), init(1), xi(2), xi(3));
  const Eigen::Matrix<Real, 2, 1> c = Ci.template topRows<2>() * state;
  return {xi(0), xi(1), xi(2), xi(3) * w, c(0), c(1)};
}

// |a - b| relative to |b| above 1, absolute below (the accuracy convention of the issues).
inline double relative_error(double a, long double b) {
  const long double d = std::abs(static_cast<long double>(a) - b);
  return static_cast<double>(std::abs(b) > 1 ? d / std::abs(b) : d);
}

}  // namespace pedilab::test

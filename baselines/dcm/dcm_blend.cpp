// The DCM planner's VRP polynomials (see dcm_blend.hpp).
#include "baselines/dcm/dcm_blend.hpp"

#include <cmath>

#include <Eigen/Dense>

namespace pedilab {

std::array<double, 4> hermite_blend_vrp(double omega, double duration, double xi0, double r0, double xi1, double r1) {
  const double w = omega;
  const double h = duration;
  const double dxi0 = w * (xi0 - r0);
  const double dxi1 = w * (xi1 - r1);
  // q = xi0 + dxi0 tau + q2 tau^2 + q3 tau^3
  const double q2 = (3.0 * (xi1 - xi0) / h - 2.0 * dxi0 - dxi1) / h;
  const double q3 = (2.0 * (xi0 - xi1) / h + dxi0 + dxi1) / (h * h);
  // r = q - q'/w; its constant term is r0 itself (not xi0 - dxi0 / w, which rounds).
  return {r0, dxi0 - 2.0 * q2 / w, q2 - 3.0 * q3 / w, q3};
}

std::array<double, 4> settling_vrp(double omega, double T, double x0, double v0, double r0, double target) {
  // The LIPM response at T, from rest at 0, to each VRP term u^j with u = tau / T (scaled so the
  // columns are of one size), and the response of the state (x0, v0) under the constant r0.
  const double w = omega;
  const double ch = std::cosh(w * T);
  const double sh = std::sinh(w * T);
  const double wT = w * T;
  Eigen::Matrix3d response;  // rows: x(T), x'(T) T, r(T); columns: u, u^2, u^3
  response << 1.0 - sh / wT, 1.0 + 2.0 * (1.0 - ch) / (wT * wT), 1.0 + 6.0 / (wT * wT) - 6.0 * sh / (wT * wT * wT),
      1.0 - ch, 2.0 - 2.0 * sh / wT, 3.0 + 6.0 * (1.0 - ch) / (wT * wT),
      1.0, 1.0, 1.0;
  const double x_free = r0 + (x0 - r0) * ch + v0 * sh / w;
  const double v_free = (x0 - r0) * w * sh + v0 * ch;
  const Eigen::Vector3d wanted(target - x_free, -v_free * T, target - r0);
  const Eigen::Vector3d scaled = response.partialPivLu().solve(wanted);
  return {r0, scaled(0) / T, scaled(1) / (T * T), scaled(2) / (T * T * T)};
}

}  // namespace pedilab

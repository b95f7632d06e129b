#include "core/lipm/boundary_map.hpp"

#include <Eigen/LU>
#include <cmath>

namespace pedilab {

SolutionForm solution_form_for(double beta) {
  return std::abs(beta - 1.0) < kBeta1Band ? SolutionForm::Beta1 : SolutionForm::General;
}

double relative_decay(double beta, double s) {
  const double e = beta - 1.0;
  const double x = e * s;
  if (x == 0.0) return s;
  // expm1 keeps full precision for small |x|; beyond 1e-2 the plain exp loses < 2e-14 relative
  // and costs half as much.
  return (std::abs(x) < 1e-2 ? -std::expm1(-x) : 1.0 - std::exp(-x)) / e;
}

void compute_boundary_map(double omega, double T, double beta, BoundaryMap& out) {
  out.form = solution_form_for(beta);
  const double s = omega * T;
  const double L = std::exp(s);
  const double e = 1.0 / L;
  // Beta1 basis: columns [e^{wt} | e^{-wt} | psi | 1 - psi] at t = 0 and T, x and x'/w.
  // psi(0) = 0, psi'(0)/w = 1/(beta+1); psi(T) = e h/(beta+1), psi'(T)/w = e (1 - beta h)/(beta+1)
  // with h = relative_decay(beta, wT); at beta = 1 these are the note's 0, 1/2, s e/2, (1-s) e/2.
  const double h = relative_decay(beta, s);
  const double psi0_rate = 1.0 / (beta + 1.0);
  const double psiT = e * h / (beta + 1.0);
  const double psiT_rate = e * (1.0 - beta * h) / (beta + 1.0);
  Eigen::Matrix4d stable;
  stable << 1.0, 1.0, 0.0, 1.0,
            1.0, -1.0, psi0_rate, -psi0_rate,
            L, e, psiT, 1.0 - psiT,
            L, -e, psiT_rate, -psiT_rate;
  // Eigen's fixed-size 4x4 inverse (cofactors): relative error ~1e-15 per entry up to w T = 15.
  const Eigen::Matrix4d stable_inverse = stable.inverse();
  if (out.form == SolutionForm::Beta1) {
    out.C = stable;
    out.C_inverse = stable_inverse;
    return;
  }
  // General form (14). With b = beta^2 - 1 and E = e^{-beta w T}:
  const double b = beta * beta - 1.0;
  const double E = std::exp(-beta * s);
  out.C << 1.0, 1.0, -1.0 / b, 1.0 + 1.0 / b,
           1.0, -1.0, beta / b, -beta / b,
           L, e, -E / b, 1.0 + E / b,
           L, -e, beta * E / b, -beta * E / b;
  // C = stable M with M: C2_beta1 = C2 - (xZ0 - xZT)/b, so C^-1 = M^-1 stable^-1, where M^-1 adds
  // (row xZ0 - row xZT)/b to the C2 row. Exact, and as accurate as the stable inverse.
  out.C_inverse = stable_inverse;
  out.C_inverse.row(1) += (stable_inverse.row(2) - stable_inverse.row(3)) / b;
}

}  // namespace pedilab

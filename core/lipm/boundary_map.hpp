#pragma once
// The boundary map of eq. (13): [xG0, v0/w, xGT, vT/w]^T = C [C1, C2, xZ0, xZT]^T, for the ZMP
// function (10), in the two forms of the general solution:
//   General (beta != 1, eq. (11)-(14)):
//     x = C1 e^{wt} + C2 e^{-wt} + (xZT - xZ0)/(beta^2 - 1) e^{-beta w t} + xZT
//   Beta1 (the equations note's beta = 1 matrix; the extracted paper's (58) has wrong signs):
//     x = C1 e^{wt} + C2 e^{-wt} + (xZ0 - xZT) psi(t) + xZT,
//     psi(t) = (e^{-wt} - e^{-beta w t}) / (beta^2 - 1)  ->  w t e^{-wt} / 2 at beta = 1.
// The Beta1 basis is well conditioned for every beta (psi is evaluated with expm1), and at beta = 1
// it is exactly the note's matrix and solution (57). The General basis differs from it only by
// C2_general = C2_beta1 + (xZ0 - xZT) / (beta^2 - 1), which becomes ill conditioned as beta -> 1.
// So C^-1 is always computed from the Beta1 basis and converted exactly; the General form is
// reported for |beta - 1| >= kBeta1Band, the Beta1 form inside the band.

#include <Eigen/Core>

namespace pedilab {

enum class SolutionForm { General, Beta1 };

// Half-width of the band |beta - 1| < kBeta1Band in which C1, C2 are reported in the Beta1 form.
// Both forms are exact at every beta (the Beta1 form evaluates psi at the actual beta, not at 1),
// so the band only decides which coefficients are reported: outside it the paper's general-form
// coefficients, whose C2 grows like 1/|beta^2 - 1|, inside it the finite Beta1-form ones.
inline constexpr double kBeta1Band = 1e-7;

SolutionForm solution_form_for(double beta);

struct BoundaryMap {
  Eigen::Matrix4d C;          // of the form in use
  Eigen::Matrix4d C_inverse;  // d_ij of eq. (15), same form
  SolutionForm form = SolutionForm::General;
};

// Fills C and its inverse for omega > 0, T > 0, beta > 0 (C is regular there: paper, App. I, II).
// Allocation-free.
void compute_boundary_map(double omega, double T, double beta, BoundaryMap& out);

// 1 / (beta^2 - 1) as 1 / ((beta + 1)(beta - 1)), without the cancellation of beta * beta - 1.
// Solver and trajectory use this one expression, so that the General form's large terms
// (xZ0 - xZT) / (beta^2 - 1) cancel to rounding at t = 0.
inline double inverse_beta_squared_minus_1(double beta) { return 1.0 / (beta + 1.0) / (beta - 1.0); }

// (1 - e^{-(beta - 1) s}) / (beta - 1), continuous at beta = 1 (where it is s): the factor that
// keeps psi and its derivative exact near beta = 1.
double relative_decay(double beta, double s);

}  // namespace pedilab

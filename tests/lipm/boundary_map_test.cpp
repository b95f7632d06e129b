// The boundary map C of eq. (13)-(14) and the note's beta = 1 form: regularity, inverse, and that
// C really maps the general solution's coefficients to its boundary states.
#include <gtest/gtest.h>

#include <cmath>

#include "core/lipm/boundary_map.hpp"
#include "tests/support/random_problems.hpp"

namespace pedilab {
namespace {

// x(t) and x'(t)/w of the general solution, evaluated directly from the note's formulas.
Eigen::Vector2d general_solution(double w, double beta, SolutionForm form, const Eigen::Vector4d& c,
                                 double t) {
  const double C1 = c(0), C2 = c(1), xZ0 = c(2), xZT = c(3);
  const double ep = std::exp(w * t), em = std::exp(-w * t);
  if (form == SolutionForm::General) {
    const double b = beta * beta - 1.0, E = std::exp(-beta * w * t);
    return {C1 * ep + C2 * em + (xZT - xZ0) / b * E + xZT,
            C1 * ep - C2 * em - beta * (xZT - xZ0) / b * E};
  }
  return {C1 * ep + C2 * em - 0.5 * (xZT - xZ0) * w * t * em + xZT,
          C1 * ep - C2 * em - 0.5 * (xZT - xZ0) * (1.0 - w * t) * em};
}

TEST(BoundaryMap, InverseIsExactForBothForms) {
  test::ProblemGenerator gen(7);
  for (int i = 0; i < 300; ++i) {
    // Planning range: w = sqrt(g / zG) for zG in 0.1..1 m, T up to 1.5 s, beta 0.05..4.
    const double beta = i % 3 == 0 ? 1.0 : gen.uniform(0.05, 4.0);
    const double w = gen.uniform(3.0, 10.0), T = gen.uniform(0.1, 1.5);
    BoundaryMap map;
    compute_boundary_map(w, T, beta, map);
    // Rounding scales with the condition number (C holds e^{wT}): compare relative to it.
    const double condition = map.C.cwiseAbs().maxCoeff() * map.C_inverse.cwiseAbs().maxCoeff();
    EXPECT_LT((map.C * map.C_inverse - Eigen::Matrix4d::Identity()).cwiseAbs().maxCoeff(),
              1e-14 * condition)
        << "w=" << w << " T=" << T << " beta=" << beta;
    EXPECT_LT((map.C_inverse * map.C - Eigen::Matrix4d::Identity()).cwiseAbs().maxCoeff(),
              1e-14 * condition);
  }
}

TEST(BoundaryMap, MapsCoefficientsToTheBoundaryStatesOfTheGeneralSolution) {
  test::ProblemGenerator gen(11);
  for (int i = 0; i < 200; ++i) {
    const double beta = i % 4 == 0 ? 1.0 : gen.uniform(0.1, 3.0);
    const double w = gen.uniform(3.0, 8.0), T = gen.uniform(0.3, 0.9);
    BoundaryMap map;
    compute_boundary_map(w, T, beta, map);
    const Eigen::Vector4d coefficients = Eigen::Vector4d::Random() * 0.1;
    Eigen::Vector4d states;
    states << general_solution(w, beta, map.form, coefficients, 0.0),
        general_solution(w, beta, map.form, coefficients, T);
    EXPECT_LT((map.C * coefficients - states).cwiseAbs().maxCoeff(), 1e-12);
  }
}

TEST(BoundaryMap, Beta1FormOnlyInsideTheBand) {
  EXPECT_EQ(solution_form_for(1.0), SolutionForm::Beta1);
  EXPECT_EQ(solution_form_for(1.0 + 0.5 * kBeta1Band), SolutionForm::Beta1);
  EXPECT_EQ(solution_form_for(1.0 - 0.5 * kBeta1Band), SolutionForm::Beta1);
  EXPECT_EQ(solution_form_for(1.0 + 2.0 * kBeta1Band), SolutionForm::General);
  EXPECT_EQ(solution_form_for(1.0 - 2.0 * kBeta1Band), SolutionForm::General);
  EXPECT_EQ(solution_form_for(0.5), SolutionForm::General);
}

}  // namespace
}  // namespace pedilab

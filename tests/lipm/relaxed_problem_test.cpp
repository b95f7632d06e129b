// The closed-form D and s of pose_relaxed_problem against rows 3-4 of the full 4x4 inverse of C.
#include <gtest/gtest.h>

#include "core/lipm/boundary_map.hpp"
#include "core/lipm/relaxed_problem.hpp"
#include "tests/support/random_problems.hpp"

namespace pedilab {
namespace {

TEST(RelaxedProblem, ClosedFormRowsEqualTheInverseOfC) {
  test::ProblemGenerator gen(8);
  for (int i = 0; i < 400; ++i) {
    const double beta = i % 4 == 0 ? 1.0 : (i % 4 == 1 ? 1.0 + gen.uniform(-1e-6, 1e-6)
                                                       : gen.uniform(0.05, 4.0));
    IntervalProblem p = gen.next(beta);
    p.omega = gen.uniform(3.0, 10.0);
    p.T = gen.uniform(0.05, 1.5);
    RelaxedProblem relaxed;
    pose_relaxed_problem(p, relaxed);
    BoundaryMap map;
    compute_boundary_map(p.omega, p.T, p.beta, map);
    const Eigen::Matrix4d& Ci = map.C_inverse;
    Eigen::Matrix<double, 2, 4> D;
    D << 1, 0, -Ci(2, 2), -Ci(2, 3), 0, 1, -Ci(3, 2), -Ci(3, 3);
    const Eigen::Vector2d s = Ci.block<2, 2>(2, 0) * relaxed.initial_scaled;
    const double scale = 1.0 + D.cwiseAbs().maxCoeff();
    // D grows like 1/(wT)^2 for short intervals; relative error measured below 5e-13.
    EXPECT_LT((relaxed.D - D).cwiseAbs().maxCoeff(), 1e-12 * scale) << i;
    // s sums terms of size e^{wT} |xG0| (w T up to 15 here): measured worst 3.4e-12.
    EXPECT_LT((relaxed.s - s).cwiseAbs().maxCoeff(), 1e-11) << i;
    EXPECT_EQ(relaxed.form, map.form);
  }
}

TEST(RelaxedProblem, CostAndResidualOfTheDesiredValues) {
  test::ProblemGenerator gen(9);
  const IntervalProblem p = gen.next(0.5);
  RelaxedProblem relaxed;
  pose_relaxed_problem(p, relaxed);
  EXPECT_EQ(relaxed_cost(relaxed, relaxed.xi_desired), 0.0);
  Eigen::Vector4d xi = relaxed.xi_desired;
  xi(2) += 0.01;
  EXPECT_NEAR(relaxed_cost(relaxed, xi), 0.5 * 1e-4 / p.weights.q3, 1e-18);
}

}  // namespace
}  // namespace pedilab

// The piecewise LIPM trajectory representation: every kind of piece is an exact solution of (3).
#include <gtest/gtest.h>

#include <cmath>

#include "core/lipm/axis_trajectory.hpp"
#include "tests/support/lipm_integration.hpp"

namespace pedilab {
namespace {

TEST(AxisTrajectory, CubicPieceFromStateStartsThereAndSolvesTheModel) {
  const double w = 5.8;
  const std::array<double, 4> poly{0.01, -0.2, 0.5, -0.3};
  const LipmPiece piece = AxisTrajectory::piece_from_state(w, 0.0, 0.03, -0.1, poly);
  const AxisSample start = evaluate_piece(piece, w, 0.0);
  EXPECT_NEAR(start.position, 0.03, 1e-15);
  EXPECT_NEAR(start.velocity, -0.1, 1e-15);
  const double T = 0.7;
  const auto reached = test::integrate_lipm(w, T, 0.03, -0.1, [&](double t) {
    return evaluate_piece(piece, w, t).zmp;
  });
  const AxisSample end = evaluate_piece(piece, w, T);
  EXPECT_NEAR(end.position, reached.position, 1e-10);
  EXPECT_NEAR(end.velocity, reached.velocity, 1e-10);
}

TEST(AxisTrajectory, ChainedPiecesAreContinuousAndSolveTheModel) {
  const double w = 6.0, T = 0.6;
  AxisTrajectory trajectory;
  trajectory.reset(w, T);
  double x = 0.0, v = 0.2;
  for (int k = 0; k < 3; ++k) {
    const double t0 = 0.2 * k;
    const std::array<double, 4> poly{0.02 * k, 0.1, -0.1 * k, 0.0};
    LipmPiece piece = AxisTrajectory::piece_from_state(w, t0, x, v, poly);
    trajectory.add_piece(piece);
    const AxisSample end = evaluate_piece(piece, w, 0.2);
    x = end.position;
    v = end.velocity;
  }
  const auto reached = test::integrate_lipm(trajectory, 0.0, 0.2);
  EXPECT_NEAR(trajectory.evaluate(T).position, reached.position, 1e-9);
  EXPECT_NEAR(trajectory.evaluate(T).velocity, reached.velocity, 1e-9);
}

TEST(AxisTrajectory, FirstEntryOfTheExponentialZmpIsAnalytic) {
  IntervalSolution s;
  s.boundary = {0.047, -0.047, 0.0, 0.0};
  IntervalProblem p;
  p.omega = 5.8;
  p.T = 0.7;
  p.beta = 0.5;
  AxisTrajectory trajectory;
  trajectory.set_exponential(p, s);
  const Range sole{-0.047 - 0.0345, -0.047 + 0.0345};
  const auto entry = trajectory.first_entry(sole);
  ASSERT_TRUE(entry.has_value());
  EXPECT_NEAR(trajectory.zmp(*entry), sole.upper, 1e-12);
  EXPECT_GT(trajectory.zmp(*entry - 1e-6), sole.upper);
  EXPECT_FALSE(trajectory.first_entry(Range{0.2, 0.3}).has_value());
  EXPECT_EQ(*trajectory.first_entry(Range{0.0, 0.1}), 0.0);
}

TEST(AxisTrajectory, FirstEntryOfAPolynomialPieceIsExact) {
  AxisTrajectory trajectory;
  trajectory.reset(5.0, 1.0);
  trajectory.add_piece(AxisTrajectory::piece_from_state(5.0, 0.0, 0.0, 0.0, {0.0, 1.0, 0.0, 0.0}));
  const auto entry = trajectory.first_entry(Range{0.25, 0.5});
  ASSERT_TRUE(entry.has_value());
  EXPECT_NEAR(*entry, 0.25, 1e-12);
}

TEST(AxisTrajectory, JerkAndZmpRateAreTheDerivativesOfAccelerationAndZmp) {
  // Every kind of piece: the exponential ZMP in the general and the beta = 1 form, and a cubic.
  const double w = 5.8;
  LipmPiece general = AxisTrajectory::piece_from_state(w, 0.0, 0.01, 0.2, {0.02, 0.0, 0.0, 0.0});
  general.exp_amplitude = 0.03;
  general.exp_rate = 0.5;
  LipmPiece resonant = general;
  resonant.form = SolutionForm::Beta1;
  resonant.exp_rate = 1.0;
  const LipmPiece cubic = AxisTrajectory::piece_from_state(w, 0.0, 0.0, 0.1, {0.01, -0.2, 0.5, -0.3});
  for (const LipmPiece& piece : {general, resonant, cubic}) {
    for (double tau : {0.05, 0.3, 0.6}) {
      const double h = 1e-5;
      const AxisSample s = evaluate_piece(piece, w, tau);
      const AxisSample after = evaluate_piece(piece, w, tau + h), before = evaluate_piece(piece, w, tau - h);
      EXPECT_NEAR(s.jerk, (after.acceleration - before.acceleration) / (2.0 * h), 1e-6) << "tau = " << tau;
      EXPECT_NEAR(s.zmp_rate, (after.zmp - before.zmp) / (2.0 * h), 1e-8) << "tau = " << tau;
      EXPECT_DOUBLE_EQ(piece_zmp(piece, w, tau), s.zmp);
    }
  }
}

TEST(AxisTrajectory, RefusesUnorderedPieces) {
  AxisTrajectory trajectory;
  trajectory.reset(5.0, 1.0);
  EXPECT_THROW(trajectory.add_piece(LipmPiece{.t0 = 0.1}), std::logic_error);
  trajectory.add_piece(LipmPiece{.t0 = 0.0});
  EXPECT_THROW(trajectory.add_piece(LipmPiece{.t0 = 0.0}), std::logic_error);
}

// A replan's rest spliced in at t: what came before t stays bit for bit, from t on the rest's
// pieces (their time shifted by t); a rest planned from the trajectory's own state at t makes
// position and velocity continuous there, and the spliced whole still solves the model.
TEST(AxisTrajectory, SplicedRestReplacesWhatFollowsAndKeepsWhatCameBefore) {
  const double w = 5.8, T = 0.5, t = 0.2;
  AxisTrajectory trajectory;
  trajectory.reset(w, T);
  trajectory.add_piece(AxisTrajectory::piece_from_state(w, 0.0, 0.0, 0.1, {0.01, 0.1, 0.0, 0.0}));
  trajectory.add_piece(AxisTrajectory::piece_from_state(w, 0.3, 0.02, 0.1, {0.03, 0.0, 0.0, 0.0}));
  const AxisSample before = trajectory.evaluate(0.1);
  const AxisSample at = trajectory.evaluate(t);
  AxisTrajectory rest;
  rest.reset(w, T - t);
  rest.add_piece(AxisTrajectory::piece_from_state(w, 0.0, at.position, at.velocity, {at.zmp, -0.2, 0.0, 0.0}));
  trajectory.splice(t, rest);
  ASSERT_EQ(trajectory.pieces().size(), 2u) << "the piece at 0.3 is replaced";
  EXPECT_EQ(trajectory.evaluate(0.1).position, before.position);
  EXPECT_EQ(trajectory.evaluate(0.1).zmp, before.zmp);
  const AxisSample spliced = trajectory.evaluate(t);
  EXPECT_NEAR(spliced.position, at.position, 1e-15);
  EXPECT_NEAR(spliced.velocity, at.velocity, 1e-15);
  EXPECT_NEAR(spliced.zmp, at.zmp, 1e-15);
  EXPECT_NEAR(trajectory.evaluate(0.4).zmp, at.zmp - 0.2 * 0.2, 1e-15) << "the rest's local time is t - 0.2";
  const auto reached = test::integrate_lipm(trajectory, 0.0, 0.1);
  EXPECT_NEAR(trajectory.evaluate(T).position, reached.position, 1e-9);
  EXPECT_NEAR(trajectory.evaluate(T).velocity, reached.velocity, 1e-9);
}

TEST(AxisTrajectory, RefusesASpliceOfAnotherOmegaOrOutsideTheInterval) {
  AxisTrajectory trajectory;
  trajectory.reset(5.8, 0.5);
  trajectory.add_piece(AxisTrajectory::piece_from_state(5.8, 0.0, 0.0, 0.0, {0.0, 0.0, 0.0, 0.0}));
  AxisTrajectory other;
  other.reset(6.0, 0.3);
  other.add_piece(AxisTrajectory::piece_from_state(6.0, 0.0, 0.0, 0.0, {0.0, 0.0, 0.0, 0.0}));
  EXPECT_THROW(trajectory.splice(0.2, other), std::logic_error);
  AxisTrajectory rest;
  rest.reset(5.8, 0.3);
  rest.add_piece(AxisTrajectory::piece_from_state(5.8, 0.0, 0.0, 0.0, {0.0, 0.0, 0.0, 0.0}));
  EXPECT_THROW(trajectory.splice(0.0, rest), std::logic_error);
  EXPECT_THROW(trajectory.splice(0.5, rest), std::logic_error);
}

}  // namespace
}  // namespace pedilab

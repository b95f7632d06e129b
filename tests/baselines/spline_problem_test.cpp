// The spline-ZMP problem itself and its options, whichever solver: the affine end-state map, the
// centring quadrature, the QP form, the margin's rows; what each option does to the plans (a larger
// margin keeps the ZMP further in, a larger centring weight closer to the footstep reference, a
// larger smoothness weight less curved); feasibility whatever the initial state; refused options.
// The plans come from nlp-qp, the fastest of the four solvers of the same problem (their agreement
// is spline_planner_test's).
#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <random>
#include <span>

#include <gmock/gmock.h>

#include "tests/baselines/spline_cases.hpp"

namespace pedilab {
namespace {

constexpr const char* kPlanner = "nlp-qp";

IntervalPlan first_interval(const OptionValues& overrides = {}) {
  return test::plan_walk(kPlanner, {test::forward_walk().front()}, test::standing_start(), overrides).front();
}

SplineVariables random_knots(unsigned seed) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> u(-0.08, 0.08);
  SplineVariables p;
  for (int i = 0; i < kSplineVariables; ++i) p(i) = u(rng);
  return p;
}

TEST(SplineZmpProblem, ItsLinearEndStateMatchesTheChainedTrajectory) {
  // The affine map [x(T), v(T)] = free + gain p the cost is built on, against the trajectory the
  // planner outputs for arbitrary knots.
  IntervalPlan plan = first_interval();
  const auto problem = test::problem_of(plan, SplineZmpOptions{});
  const SplineVariables p = SplineVariables::LinSpaced(-0.05, 0.07);
  write_spline_trajectories(*problem, p, plan);
  for (std::size_t a = 0; a < 2; ++a) {
    const KnotValues knots = p.segment<kSplineKnots>(static_cast<int>(a) * kSplineKnots);
    const Eigen::Vector2d end = problem->axes[a].free_end + problem->axes[a].end_gain * knots;
    EXPECT_NEAR(end(0), plan.axes[a].planned.com_end, 1e-12);
    EXPECT_NEAR(end(1), plan.axes[a].planned.velocity_end, 1e-11);
    EXPECT_EQ(plan.axes[a].planned.zmp_start, knots(0));
    EXPECT_NEAR(plan.axes[a].planned.zmp_end, knots(kSplineKnots - 1), 1e-15);
  }
  // The spline interpolates its knots and has zero curvature at both ends.
  for (int a = 0; a < 2; ++a) {
    for (int k = 0; k < kSplineKnots; ++k) {
      EXPECT_NEAR(plan.axes[static_cast<std::size_t>(a)].trajectory.zmp(k * problem->basis.h), p(a * kSplineKnots + k), 1e-14);
      EXPECT_NEAR(problem->basis.at(k * problem->basis.h).dot(p.segment<kSplineKnots>(a * kSplineKnots)),
                  p(a * kSplineKnots + k), 1e-14);
    }
    const auto& pieces = plan.axes[static_cast<std::size_t>(a)].trajectory.pieces();
    EXPECT_NEAR(pieces.front().zmp_poly[2], 0.0, 1e-12);
    const auto& last = pieces.back().zmp_poly;
    EXPECT_NEAR(2.0 * last[2] + 6.0 * last[3] * problem->basis.h, 0.0, 1e-9);
  }
}

TEST(SplineZmpProblem, ItsCentringResidualsIntegrateTheSquaredDistanceExactly) {
  // (centring / 2) (1 / T) int (zmp - r)^2 dt against Simpson's rule on 20000 intervals; the
  // transfer ends inside a segment (0.35 T = 2.8 h), where the quadrature splits it.
  IntervalPlan plan = first_interval();
  SplineZmpOptions options;
  options.centring = 0.7;
  const auto problem = test::problem_of(plan, options);
  ASSERT_GT(std::fmod(problem->reference[0].transfer_end / problem->basis.h, 1.0), 0.5);
  for (unsigned seed = 1; seed <= 3; ++seed) {
    const SplineVariables p = random_knots(seed);
    write_spline_trajectories(*problem, p, plan);
    for (std::size_t a = 0; a < 2; ++a) {
      const auto& residuals = problem->axes[a];
      const auto rows = Eigen::seqN(kGoalResiduals + kSmoothnessResiduals, kCentringResiduals);
      const double quadrature =
          0.5 * (residuals.jacobian(rows, Eigen::all) * p.segment<kSplineKnots>(static_cast<int>(a) * kSplineKnots) +
                 residuals.offset(rows))
                    .squaredNorm();
      constexpr int n = 20000;
      double simpson = 0.0;
      for (int i = 0; i <= n; ++i) {
        const double t = plan.T * i / n;
        const double d = plan.axes[a].trajectory.zmp(t) - problem->reference[a](t);
        simpson += (i == 0 || i == n ? 1.0 : (i % 2 == 1 ? 4.0 : 2.0)) * d * d;
      }
      simpson *= plan.T / (3.0 * n);
      EXPECT_NEAR(quadrature, 0.5 * options.centring / plan.T * simpson, 1e-9 * quadrature) << seed;
    }
  }
}

TEST(SplineZmpProblem, ItsQpFormIsItsLeastSquaresCost) {
  const auto problem = test::problem_of(first_interval(), SplineZmpOptions{});
  const SplineVariables zero = SplineVariables::Zero();
  for (unsigned seed = 1; seed <= 3; ++seed) {
    const SplineVariables p = random_knots(seed);
    const double qp = 0.5 * p.dot(problem->hessian * p) + problem->linear_term.dot(p);
    EXPECT_NEAR(problem->cost(p) - problem->cost(zero), qp, 1e-12 * std::abs(qp));
    SplineVariables g;
    problem->gradient(p, g);
    EXPECT_LT((g - (problem->hessian * p + problem->linear_term)).cwiseAbs().maxCoeff(), 1e-12 * g.norm());
  }
}

TEST(SplineZmpProblem, TheMarginShrinksEveryEdgeRowAndNoOtherRow) {
  const IntervalPlan plan = first_interval();
  SplineZmpOptions no_margin;
  no_margin.support_margin = 0.0;
  SplineZmpOptions margin;
  margin.support_margin = 0.012;
  const auto a = test::problem_of(plan, no_margin);
  const auto b = test::problem_of(plan, margin);
  ASSERT_EQ(a->support_rows, b->support_rows);
  EXPECT_EQ(a->support_matrix, b->support_matrix);
  int shrunk = 0, kept = 0;  // edge rows; the monotone-transfer rows, one per double-support sample
  for (int i = 0; i < a->support_rows; ++i) {
    const double shift = a->support_bound(i) - b->support_bound(i);
    EXPECT_TRUE(std::abs(shift) <= 1e-15 || std::abs(shift - 0.012) <= 1e-15) << i << ": " << shift;
    (std::abs(shift) <= 1e-15 ? kept : shrunk) += 1;
  }
  EXPECT_LT(kept, kSupportSamples);
  EXPECT_GE(shrunk, 4 * kSupportSamples);  // every sample has at least a sole's four edges
}

// Each option's effect, interval by interval from the same states (those of the forward walk
// planned with the defaults): from one state a larger weight on a term of the convex cost can only
// shrink that term at the optimum, and a larger margin only push the ZMP further in. (Over a
// stepwise walk the effects compound with the states reached: a stronger centring reached states
// from which the later intervals' ZMP lay further from the reference.)
std::vector<IntervalPlan> replanned(const std::vector<IntervalPlan>& reference, const OptionValues& overrides) {
  const auto planner = default_registries().planners.create(kPlanner, test::robot_planner_settings(), overrides);
  auto ws = planner->make_workspace();
  const auto commands = test::forward_walk();
  std::vector<IntervalPlan> out(reference.size());
  for (std::size_t k = 0; k < reference.size(); ++k) {
    planner->plan({reference[k].start, std::span(commands).subspan(k)}, *ws, out[k]);
    EXPECT_EQ(out[k].diagnostics.status, SolveStatus::Solved) << k;
  }
  return out;
}

const std::vector<IntervalPlan>& default_walk() {
  static const std::vector<IntervalPlan> plans = test::plan_walk(kPlanner, test::forward_walk());
  return plans;
}

// The least distance inside the formulation's (unshrunk) region of one interval.
double least_margin(const IntervalPlan& plan, double margin) {
  SplineZmpOptions options;
  options.support_margin = margin;
  return margin + test::least_margin_slack(plan, *test::problem_of(plan, options), margin);
}

TEST(SplineZmpOptions, ALargerMarginKeepsTheZmpFurtherFromTheEdges) {
  const double between = test::planner_traits(kPlanner).zmp_constraint->between_samples;
  std::vector<double> previous(default_walk().size(), -1.0);
  double previous_walk = -1.0;
  for (const double margin : {0.0, 0.005, 0.01, 0.015}) {
    const auto plans = replanned(default_walk(), OptionValues({{"support_margin", margin}}));
    double walk = std::numeric_limits<double>::infinity();
    for (std::size_t k = 0; k < plans.size(); ++k) {
      const double least = least_margin(plans[k], margin);
      EXPECT_GE(least, margin - between) << margin << " interval " << k;
      EXPECT_GE(least, previous[k] - 1e-7) << margin << " interval " << k;  // equal where no row binds
      previous[k] = least;
      walk = std::min(walk, least);
    }
    EXPECT_GT(walk, previous_walk + 0.004) << margin;  // the walk's binding rows: most of each 5 mm
    previous_walk = walk;
  }
}

// (1/T) int (zmp - r)^2 dt over both axes, every 0.1 ms.
double mean_squared_distance_from_reference(const IntervalPlan& plan) {
  const auto problem = test::problem_of(plan, SplineZmpOptions{});
  const int n = static_cast<int>(std::ceil(plan.T / 1e-4));
  double sum = 0.0;
  for (std::size_t a = 0; a < 2; ++a) {
    for (int i = 0; i < n; ++i) {
      const double t = plan.T * (i + 0.5) / n;
      const double d = plan.axes[a].trajectory.zmp(t) - problem->reference[a](t);
      sum += d * d / n;
    }
  }
  return sum;
}

TEST(SplineZmpOptions, ALargerCentringWeightKeepsTheZmpCloserToTheFootstepReference) {
  std::vector<double> previous(default_walk().size(), std::numeric_limits<double>::infinity());
  for (const double centring : {0.01, 0.1, 1.0}) {
    const auto plans = replanned(default_walk(), OptionValues({{"centring", centring}}));
    for (std::size_t k = 0; k < plans.size(); ++k) {
      const double distance = mean_squared_distance_from_reference(plans[k]);
      EXPECT_LE(distance, previous[k] * (1.0 + 1e-9)) << centring << " interval " << k;
      previous[k] = distance;
    }
  }
  // And by a clear factor on the steps (the stops start and end on their reference; on the steps
  // the goal terms keep the ZMP 2 cm RMS from it, measured).
  const auto weak = replanned(default_walk(), OptionValues({{"centring", 0.01}}));
  const auto strong = replanned(default_walk(), OptionValues({{"centring", 1.0}}));
  for (std::size_t k = 0; k < 4; ++k) {
    EXPECT_LT(mean_squared_distance_from_reference(strong[k]), 0.7 * mean_squared_distance_from_reference(weak[k])) << k;
  }
}

// int zmp''^2 dt over both axes (exact per cubic piece by Simpson's rule).
double curvature_energy(const IntervalPlan& plan) {
  double sum = 0.0;
  for (const AxisPlan& axis : plan.axes) {
    const auto& pieces = axis.trajectory.pieces();
    for (std::size_t k = 0; k < pieces.size(); ++k) {
      const double end = k + 1 < pieces.size() ? pieces[k + 1].t0 : plan.T;
      const double h = end - pieces[k].t0;
      const auto& c = pieces[k].zmp_poly;
      const auto curvature = [&](double tau) { return 2.0 * c[2] + 6.0 * c[3] * tau; };
      const double a = curvature(0.0), m = curvature(0.5 * h), b = curvature(h);
      sum += h / 6.0 * (a * a + 4.0 * m * m + b * b);
    }
  }
  return sum;
}

TEST(SplineZmpOptions, ALargerSmoothnessWeightBendsTheZmpLess) {
  std::vector<double> previous(default_walk().size(), std::numeric_limits<double>::infinity());
  double weakest = 0.0, strongest = 0.0;
  for (const double smoothness : {1e-5, 1e-3, 1e-1}) {
    const auto plans = replanned(default_walk(), OptionValues({{"smoothness", smoothness}}));
    double total = 0.0;
    for (std::size_t k = 0; k < plans.size(); ++k) {
      const double energy = curvature_energy(plans[k]);
      EXPECT_LE(energy, previous[k] * (1.0 + 1e-9)) << smoothness << " interval " << k;
      previous[k] = energy;
      total += energy;
    }
    (smoothness == 1e-5 ? weakest : strongest) = total;
  }
  EXPECT_LT(strongest, 0.5 * weakest);
}

TEST(SplineZmpOptions, EveryIntervalIsFeasibleWhateverItsInitialState) {
  // zmp(0) is a variable: a COM outside the shrunk hull, moving fast, with the largest margin the
  // schema admits, still leaves the rows satisfiable (the ZMP at the support sole's centre).
  PlannerState start = test::standing_start();
  start.com.position.head<2>() << -0.06, 0.09;
  start.com.velocity.head<2>() << 0.4, 0.5;
  for (const std::string& planner : test::spline_planners()) {
    for (const double margin : {0.0, 0.03}) {
      const IntervalPlan plan = test::plan_walk(planner, {test::forward_walk().front()}, start,
                                                OptionValues({{"support_margin", margin}}))
                                    .front();
      // The solver solved it: Diverged only ever replaces Solved (the COM of this start runs away
      // beyond the leg's reach, which the shared check reports).
      EXPECT_TRUE(plan.diagnostics.status == SolveStatus::Solved || plan.diagnostics.status == SolveStatus::Diverged)
          << planner << " " << margin << ": " << describe_outcome(plan.diagnostics);
      EXPECT_LE(plan.diagnostics.constraint_violation, 1e-7) << planner;
    }
  }
}

TEST(SplineZmpOptions, AreRefusedWhenTheyLeaveNoSoleOrNoCostOnTheInteriorKnots) {
  const auto refusal = [](const std::string& planner, const PlannerSettings& settings, const OptionValues& options) {
    try {
      default_registries().planners.create(planner, settings, options);
    } catch (const std::invalid_argument& e) {
      return std::string(e.what());
    }
    return std::string("(accepted)");
  };
  PlannerSettings narrow = test::robot_planner_settings();
  narrow.sole.width = 0.05;  // half of it: 25 mm
  for (const std::string& planner : test::spline_planners()) {
    SCOPED_TRACE(planner);
    EXPECT_THAT(refusal(planner, narrow, OptionValues({{"support_margin", 0.026}})), ::testing::HasSubstr("support_margin"));
    EXPECT_EQ(refusal(planner, narrow, OptionValues({{"support_margin", 0.024}})), "(accepted)");
    EXPECT_THAT(refusal(planner, test::robot_planner_settings(), OptionValues({{"centring", 0.0}, {"smoothness", 0.0}})),
                ::testing::HasSubstr("centring"));
    EXPECT_THAT(refusal(planner, test::robot_planner_settings(), OptionValues({{"support_margin", 0.05}})),
                ::testing::HasSubstr("support_margin"));  // beyond the schema's range
  }
}

}  // namespace
}  // namespace pedilab

// preview: the Riccati solution and gains, the footstep reference, and the controller's known
// behaviour (rest on a constant reference, anticipation of a step, tracking after it), as a
// stepwise planner producing exact LIPM trajectories, continuous across the seams (no reset: the
// COM acceleration and the ZMP carry over, and the stepwise plan follows one run of the same law
// over the whole walk).
#include <gtest/gtest.h>

#include <Eigen/Eigenvalues>

#include "baselines/preview/footstep_reference.hpp"
#include "baselines/preview/preview_gains.hpp"
#include "baselines/preview/preview_planner.hpp"
#include "core/planning/plan_sequence.hpp"
#include "experiments/registry/default_registries.hpp"
#include "tests/baselines/forward_walk.hpp"
#include "tests/support/lipm_integration.hpp"
#include "tests/support/robot_settings.hpp"
#include "tests/support/scenarios.hpp"

namespace pedilab {
namespace {

constexpr double kGravity = 9.80665;

PreviewGains paper_gains() { return compute_preview_gains(0.005, 0.29, kGravity, 1.6, PreviewControlWeights{}); }

// The augmented incremental system of preview_gains.hpp, rebuilt here from A, B, C.
void augmented(const PreviewGains& g, Eigen::Matrix4d& A, Eigen::Vector4d& B) {
  A.setZero();
  A(0, 0) = 1.0;
  A.block<1, 3>(0, 1) = g.C * g.A;
  A.block<3, 3>(1, 1) = g.A;
  B << g.C.dot(g.B), g.B;
}

TEST(PreviewGains, SolveTheRiccatiEquationAndStabilise) {
  const PreviewGains g = paper_gains();
  Eigen::Matrix4d A;
  Eigen::Vector4d B;
  augmented(g, A, B);
  Eigen::Matrix4d Q = Eigen::Matrix4d::Zero();
  Q(0, 0) = 1.0;
  const double R = 1e-6;
  const Eigen::Matrix4d& P = g.P;
  const double S = R + B.dot(P * B);
  const Eigen::Matrix4d residual =
      Q + A.transpose() * P * A - A.transpose() * P * B * (B.transpose() * P * A) / S - P;
  EXPECT_LT(residual.cwiseAbs().maxCoeff() / P.cwiseAbs().maxCoeff(), 1e-10);
  EXPECT_LT(g.dare_relative_residual, 1e-10);
  EXPECT_LT((P - P.transpose()).cwiseAbs().maxCoeff(), 1e-12 * P.cwiseAbs().maxCoeff());
  EXPECT_GT(P.eigenvalues().real().minCoeff(), 0.0);  // positive definite here (Q weighs the ZMP)
  // The gains are the LQ feedback of that P, and the closed loop is stable.
  Eigen::RowVector4d K;
  K << g.Gi, g.Gx;
  EXPECT_LT((K - B.transpose() * P * A / S).cwiseAbs().maxCoeff(), 1e-9 * K.cwiseAbs().maxCoeff());
  const Eigen::Matrix4d closed = A - B * K;
  EXPECT_LT(closed.eigenvalues().cwiseAbs().maxCoeff(), 1.0);
  EXPECT_LT(g.doubling_steps, 40);  // quadratic convergence
}

TEST(PreviewGains, PreviewGainsStartAtMinusGiAndVanishWithinThePreview) {
  const PreviewGains g = paper_gains();
  ASSERT_EQ(g.Gp.size(), 320u);  // 1.6 s at 5 ms
  EXPECT_DOUBLE_EQ(g.Gp.front(), -g.Gi);
  EXPECT_LT(std::abs(g.Gp.back()), 1e-3 * std::abs(g.Gp.front()));
  // Shifting the COM and the whole reference by d must not change the control (the servo has an
  // integrator): Gx(0) = -sum_j Gp(j) for an infinite preview, to the truncation for 1.6 s.
  double sum = 0.0;
  for (double v : g.Gp) sum += v;
  EXPECT_LT(std::abs(g.Gx(0) + sum), 1e-3 * std::abs(g.Gx(0)));
}

TEST(FootstepReference, FollowsTheDesiredZmpEndsThroughTheQueue) {
  const auto commands = test::forward_walk();
  std::array<std::vector<double>, 2> r;
  const double dt = 0.005, share = 0.2;
  const int count = 140 * 7 + 400;
  sample_footstep_reference(test::standing_start().feet, commands, dt, share, count, r);
  // Interval 0 (L kicks): from the left sole centre to the right one by 0.14 s, then held.
  EXPECT_DOUBLE_EQ(r[1][0], 0.047);
  EXPECT_NEAR(r[1][14], 0.0, 1e-15);
  EXPECT_DOUBLE_EQ(r[1][28], -0.047);
  EXPECT_DOUBLE_EQ(r[1][139], -0.047);
  // Interval 1 (R kicks from [0, -0.047], supported by the landed left foot at [0.05, 0.047]).
  EXPECT_NEAR(r[0][140], 0.0, 1e-15);
  EXPECT_NEAR(r[1][140], -0.047, 1e-15);
  EXPECT_NEAR(r[0][168], 0.05, 1e-15);
  EXPECT_NEAR(r[1][168], 0.047, 1e-15);
  // The S intervals: the COM target; beyond the queue: held.
  EXPECT_DOUBLE_EQ(r[0][140 * 4], 0.20);
  EXPECT_DOUBLE_EQ(r[1][140 * 4], 0.0);
  EXPECT_DOUBLE_EQ(r[0][count - 1], 0.20);
  // Agrees with the desired ends begin_interval poses for interval 0.
  const auto planner = default_registries().planners.create("bcr", test::robot_planner_settings());
  auto ws = planner->make_workspace();
  IntervalPlan plan;
  planner->plan({test::standing_start(), commands}, *ws, plan);
  EXPECT_DOUBLE_EQ(r[0][0], plan.axes[0].problem.desired.zmp_start);
  EXPECT_DOUBLE_EQ(r[1][0], plan.axes[1].problem.desired.zmp_start);
  EXPECT_DOUBLE_EQ(r[1][139], plan.axes[1].problem.desired.zmp_end);
}

std::vector<IntervalPlan> run(const PlannerState& start, const std::vector<StepCommand>& commands) {
  const auto planner = default_registries().planners.create("preview", test::robot_planner_settings());
  auto ws = planner->make_workspace();
  std::vector<IntervalPlan> plans;
  plan_sequence(*planner, *ws, start, commands, plans);
  return plans;
}

TEST(PreviewPlanner, BringsTheComToRestOverAConstantReference) {
  PlannerState start = test::standing_start();
  start.com.position.head<2>() << 0.01, -0.008;
  const std::vector<StepCommand> stay(6, test::walk_command(StepFoot::Stay, 0.0, 0.0));
  const std::vector<IntervalPlan> plans = run(start, stay);
  for (const auto& p : plans) ASSERT_EQ(p.diagnostics.status, SolveStatus::Solved);
  const PlannerState end = plans.back().end_state();
  EXPECT_LT(end.com.position.head<2>().norm(), 1e-4);
  EXPECT_LT(end.com.velocity.head<2>().norm(), 1e-4);
  EXPECT_LT(plans.back().sample(plans.back().T).zmp.norm(), 1e-4);
}

TEST(PreviewPlanner, AnticipatesAReferenceStepAndTracksIt) {
  // Rest at 0, the reference steps to 5 cm at t = 1.4 s (the third interval).
  std::vector<StepCommand> commands(2, test::walk_command(StepFoot::Stay, 0.0, 0.0));
  commands.insert(commands.end(), 4, test::walk_command(StepFoot::Stay, 0.05, 0.0));
  const std::vector<IntervalPlan> plans = run(test::standing_start(), commands);
  // Preview: the COM starts toward the step before it, the ZMP first moving the other way.
  const IntervalPlan& before = plans[1];
  double min_zmp = 0.0;
  for (int i = 0; i <= 140; ++i) min_zmp = std::min(min_zmp, before.sample(before.T * i / 140).zmp.x());
  EXPECT_GT(before.end_state().com.position.x(), 0.005);  // a tenth of the way before the step
  EXPECT_LT(min_zmp, -1e-4);
  EXPECT_NEAR(plans[0].sample(0.1).com.x(), 0.0, 1e-4);   // 1.3 s ahead: too far to react yet
  // After it: tracks to rest.
  const IntervalPlan& last = plans.back();
  EXPECT_NEAR(last.sample(last.T).zmp.x(), 0.05, 2e-4);
  EXPECT_NEAR(last.end_state().com.position.x(), 0.05, 5e-4);
  EXPECT_LT(std::abs(last.end_state().com.velocity.x()), 1e-3);
}

TEST(PreviewPlanner, ItsPiecesSolveTheModelFromTheInitialState) {
  const auto commands = test::forward_walk();
  for (const IntervalPlan& plan : run(test::standing_start(), commands)) {
    ASSERT_EQ(plan.diagnostics.status, SolveStatus::Solved);
    for (std::size_t a = 0; a < 2; ++a) {
      const AxisPlan& axis = plan.axes[a];
      EXPECT_EQ(axis.trajectory.pieces().size(), 140u);
      const AxisSample start = axis.trajectory.evaluate(0.0);
      EXPECT_NEAR(start.position, axis.problem.initial.position, 1e-15);
      EXPECT_NEAR(start.velocity, axis.problem.initial.velocity, 1e-15);
      const auto reached = test::integrate_lipm(axis.trajectory, axis.problem.initial.position,
                                                axis.problem.initial.velocity, 40);
      EXPECT_NEAR(reached.position, axis.planned.com_end, 1e-9);
      EXPECT_NEAR(reached.velocity, axis.planned.velocity_end, 1e-8);
      for (const LipmPiece& piece : axis.trajectory.pieces()) {  // cart-table: no exponential modes
        EXPECT_LT(std::abs(piece.C1) + std::abs(piece.C2), 1e-12);
      }
    }
  }
}

TEST(PreviewPlanner, CarriesTheComAccelerationAndTheZmpAcrossEverySeam) {
  // The ZMP is x - x''/w^2 with w the same on both sides (constant COM height): both continuous.
  for (const auto& path : test::shipped_scenarios()) {
    const Scenario scenario = load_scenario(path);
    const std::vector<IntervalPlan> plans = run(scenario.initial, scenario.steps);
    for (std::size_t k = 0; k + 1 < plans.size(); ++k) {
      SCOPED_TRACE(path.stem().string() + " seam " + std::to_string(k));
      const PlanSample end = plans[k].sample(plans[k].T);
      const PlanSample start = plans[k + 1].sample(0.0);
      ASSERT_EQ(plans[k].omega, plans[k + 1].omega);
      EXPECT_LT((end.com_acceleration.head<2>() - start.com_acceleration.head<2>()).cwiseAbs().maxCoeff(), 1e-9);
      EXPECT_LT((end.zmp - start.zmp).cwiseAbs().maxCoeff(), 1e-12);
      EXPECT_LT((end.com.head<2>() - start.com.head<2>()).cwiseAbs().maxCoeff(), 1e-15);
    }
  }
}

TEST(PreviewPlanner, StartsWithTheZmpUnderTheComWithoutACarriedAcceleration) {
  // The first interval, and every interval of the driver's online mode: a = 0, as standing still.
  PlannerState start = test::standing_start();
  start.com.position.head<2>() << 0.012, -0.007;
  start.com.velocity.head<2>() << 0.1, 0.05;
  const auto commands = test::forward_walk();
  const IntervalPlan plan = run(start, {commands.front()}).front();
  EXPECT_LT((plan.sample(0.0).zmp - start.com.position.head<2>()).cwiseAbs().maxCoeff(), 1e-15);
  EXPECT_LT(plan.sample(0.0).com_acceleration.head<2>().norm(), 1e-12);
}

// Kajita's law (incremental form, preview_gains.hpp) run once over the whole queue from rest, as
// a controller runs: one axis' ZMP at every control step.
std::vector<double> continuous_run(const std::vector<StepCommand>& commands, int axis, int steps_per_interval) {
  const PreviewOptions options;
  const double height = test::standing_start().com.position.z();
  const PreviewGains g = compute_preview_gains(options.dt, height, kGravity, options.preview_time, options.weights);
  const int N = static_cast<int>(g.Gp.size());
  const int K = steps_per_interval * static_cast<int>(commands.size());
  std::array<std::vector<double>, 2> reference;
  sample_footstep_reference(test::standing_start().feet, commands, options.dt, options.double_support_share, K + N + 1,
                            reference);
  const std::vector<double>& r = reference[static_cast<std::size_t>(axis)];
  Eigen::Vector3d X(test::standing_start().com.position(axis), 0.0, 0.0), previous = X;
  double u = 0.0;
  std::vector<double> zmp;
  for (int k = 0; k < K; ++k) {
    double preview = 0.0;
    for (int j = 1; j <= N; ++j) preview += g.Gp[static_cast<std::size_t>(j - 1)] * (r[k + j] - r[k + j - 1]);
    u += -g.Gi * (g.C.dot(X) - r[k]) - g.Gx.dot(X - previous) - preview;
    zmp.push_back(g.C.dot(X));
    previous = X;
    X = g.A * X + g.B * u;
  }
  return zmp;
}

TEST(PreviewPlanner, FollowsOneRunOfTheControllerOverTheWholeWalk) {
  // No per-interval reset: the stepwise plan is that run cut at the seams, up to the servo's last
  // jerk, which the contract does not carry and each seam reconstructs (measured 0.85 mm at most;
  // resetting it to 0 instead: 4.9 mm).
  const auto commands = test::forward_walk();
  const std::vector<IntervalPlan> plans = run(test::standing_start(), commands);
  constexpr int kSteps = 140;  // T = 0.7 s at 5 ms
  for (int axis = 0; axis < 2; ++axis) {
    const std::vector<double> reference = continuous_run(commands, axis, kSteps);
    double first = 0.0, later = 0.0;
    for (std::size_t i = 0; i < plans.size(); ++i) {
      for (int k = 0; k < kSteps; ++k) {
        const double t = k * 0.005;
        const double gap = std::abs(plans[i].axes[static_cast<std::size_t>(axis)].trajectory.zmp(t) -
                                    reference[i * kSteps + static_cast<std::size_t>(k)]);
        (i == 0 ? first : later) = std::max(i == 0 ? first : later, gap);
      }
    }
    EXPECT_LT(first, 1e-12) << axis;  // the same law from the same state
    EXPECT_LT(later, 1e-3) << axis;
    std::cout << "axis " << axis << ": stepwise ZMP within " << later << " m of the continuous run\n";
  }
}

TEST(PreviewPlanner, HandlesIntervalsThatAreNoMultipleOfTheControlPeriod) {
  std::vector<StepCommand> commands = test::forward_walk();
  for (auto& c : commands) c.T = 0.6523;
  for (const IntervalPlan& plan : run(test::standing_start(), commands)) {
    ASSERT_EQ(plan.diagnostics.status, SolveStatus::Solved);
    EXPECT_EQ(plan.axes[0].trajectory.pieces().size(), 131u);  // 130 full steps and a partial one
    const auto reached = test::integrate_lipm(plan.axes[0].trajectory, plan.axes[0].problem.initial.position,
                                              plan.axes[0].problem.initial.velocity, 40);
    EXPECT_NEAR(reached.position, plan.axes[0].planned.com_end, 1e-9);
  }
}

TEST(PreviewPlanner, ComputesGainsOncePerHeightAndRefusesBadOptions) {
  const PreviewPlanner planner(test::robot_planner_settings(), PreviewOptions{});
  const auto a = planner.gains_for(0.29);
  EXPECT_EQ(planner.gains_for(0.29), a);
  EXPECT_EQ(planner.gains_for(0.29 * (1.0 + 1e-12)), a);
  EXPECT_NE(planner.gains_for(0.30), a);
  PreviewOptions bad;
  bad.double_support_share = 0.0;
  EXPECT_THROW(PreviewPlanner(test::robot_planner_settings(), bad), std::invalid_argument);
  bad = PreviewOptions{};
  bad.dt = -0.005;
  EXPECT_THROW(PreviewPlanner(test::robot_planner_settings(), bad), std::invalid_argument);
}

}  // namespace
}  // namespace pedilab

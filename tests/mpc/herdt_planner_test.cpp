// mpc-herdt against its paper's properties (Herdt et al. 2010): the footsteps in the horizon are
// QP variables that answer the state (a sideways or forward push moves the landing that way,
// within the kinematic polygon), the COM tracks the velocity reference on a long walk (the
// queue's, or one fed in), every horizon QP satisfies the KKT conditions with the ZMP in its
// regions at the samples and every landing in its polygon, and the plan lands where its last QP
// put the step. Also the footstep schedule the QPs are posed from.
#include <gtest/gtest.h>

#include <cmath>
#include <iostream>

#include <fmt/format.h>

#include "baselines/mpc/footstep_schedule.hpp"
#include "baselines/mpc/herdt_planner.hpp"
#include "experiments/registry/default_registries.hpp"
#include "experiments/scenario/scenario.hpp"
#include "tests/baselines/forward_walk.hpp"
#include "tests/mpc/herdt_recorder.hpp"
#include "tests/support/robot_settings.hpp"
#include "tests/support/scenarios.hpp"

namespace pedilab {
namespace {

const PlannerSettings& settings() { return test::robot_planner_settings(); }

using test::plan_herdt_recorded;
using test::RecordedHerdtPlan;
using test::RecordedHerdtQp;

struct ConstantVelocity final : VelocityReference {
  explicit ConstantVelocity(Eigen::Vector2d v) : v_(v) {}
  Eigen::Vector2d at(double) const override { return v_; }
  Eigen::Vector2d v_;
};

TEST(FootstepSchedule, TiesTheZmpToTheFeetTheQueueSteps) {
  const auto commands = test::forward_walk();  // T = 0.7 s: L, R, L, R to x = 0.20, then three S
  const Feet feet = test::standing_start().feet;
  std::vector<FootstepSample> s;
  std::vector<Landing> landings;
  sample_footstep_schedule(feet, commands, settings().sole, 0.1, 6 + 16, 0.4, false, Eigen::Vector2d::Zero(), nullptr,
                           s, landings);
  ASSERT_EQ(s.size(), 22u);
  // The current interval: the request's feet, fixed regions. Double support (0.28 s) from the
  // kicking left sole to the right one, then the right sole.
  EXPECT_TRUE(s[0].fixed_region);
  EXPECT_NEAR(s[0].weight.x(), 1.0 - 0.1 / 0.28, 1e-15);
  EXPECT_NEAR(s[0].weight.y(), 0.1 / 0.28, 1e-15);
  const SupportRegion hull = SupportRegion::hull_of_soles(feet.left.head<2>(), feet.right.head<2>(), settings().sole);
  EXPECT_NEAR(s[0].polygon.depth(Eigen::Vector2d::Zero()), hull.signed_distance(Eigen::Vector2d::Zero()), 1e-15);
  // A ZMP starting at the midpoint is in the right sole's x range, not its y range: held above it.
  ASSERT_EQ(s[0].entry_guard.count, 1);
  EXPECT_EQ(s[0].entry_guard.normal[0], Eigen::Vector2d(0.0, -1.0));
  EXPECT_NEAR(s[0].entry_guard.depth(Eigen::Vector2d(0.0, -0.047 + 0.5 * settings().sole.width)), 0.0, 1e-15);
  EXPECT_EQ(s[2].entry_guard.count, 0);  // single support
  EXPECT_EQ(s[7].entry_guard.count, 0);  // the next interval's double support
  for (std::size_t i = 2; i < 7; ++i) {  // 0.3 .. 0.7 s, the end of the interval in its support sole
    EXPECT_TRUE(s[i].fixed_region) << i;
    EXPECT_EQ(s[i].weight, Eigen::Vector2d(0.0, 1.0)) << i;
    EXPECT_NEAR(s[i].polygon.depth(Eigen::Vector2d(0.0, -0.047)), 0.5 * settings().sole.width, 1e-15) << i;
  }
  // The next interval: the right foot kicks from the request's position toward the left landing,
  // a QP variable: a sliding sole, the weights as before.
  EXPECT_FALSE(s[7].fixed_region);
  EXPECT_EQ(s[7].feet[0].landing, 0);
  EXPECT_EQ(s[7].feet[1].landing, -1);
  EXPECT_NEAR(s[7].weight.y(), 1.0 - 0.1 / 0.28, 1e-12);
  EXPECT_NEAR(s[7].polygon.depth(Eigen::Vector2d::Zero()), 0.5 * settings().sole.width, 1e-15);
  // The landings before the last sample (2.2 s): three, each from the foot that supports it.
  ASSERT_EQ(landings.size(), 3u);
  EXPECT_EQ(landings[0].command, 0u);
  EXPECT_EQ(landings[0].foot, StepFoot::Left);
  EXPECT_NEAR(landings[0].time, 0.7, 1e-15);
  EXPECT_EQ(landings[0].support.landing, -1);
  EXPECT_EQ(landings[0].support.fixed, Eigen::Vector2d(0.0, -0.047));
  EXPECT_EQ(landings[0].commanded, Eigen::Vector2d(0.05, 0.047));
  EXPECT_EQ(landings[1].support.landing, 0);
  EXPECT_EQ(landings[2].support.landing, 1);
  // The queue's velocity: the commanded feet's midpoint moves 2.5 cm in the first step, 5 cm after.
  EXPECT_NEAR(s[3].velocity_reference.x(), 0.025 / 0.7, 1e-15);
  EXPECT_NEAR(s[10].velocity_reference.x(), 0.05 / 0.7, 1e-15);
  EXPECT_EQ(s[10].velocity_reference.y(), 0.0);
  // A velocity fed in replaces it everywhere.
  const ConstantVelocity fed(Eigen::Vector2d(0.12, -0.01));
  sample_footstep_schedule(feet, commands, settings().sole, 0.1, 6 + 16, 0.4, false, Eigen::Vector2d::Zero(), &fed, s,
                           landings);
  for (const FootstepSample& sample : s) EXPECT_EQ(sample.velocity_reference, Eigen::Vector2d(0.12, -0.01));
}

TEST(FootstepSchedule, StopsOnTheFeetMidpoint) {
  const Scenario start_stop = test::shipped_scenario("start-stop");  // S, L, R (closing), S
  std::vector<FootstepSample> s;
  std::vector<Landing> landings;
  sample_footstep_schedule(start_stop.initial.feet, start_stop.steps, settings().sole, 0.1, 25, 0.4, false,
                           Eigen::Vector2d::Zero(), nullptr, s, landings);
  EXPECT_TRUE(s[0].fixed_region);  // the first S: the request's feet, their hull, the midpoint
  EXPECT_EQ(s[0].weight, Eigen::Vector2d(0.5, 0.5));
  // The final S (from 1.3 s) and beyond the queue: between the two landings, a sliding sole.
  for (std::size_t i = 13; i < 25; ++i) {
    EXPECT_FALSE(s[i].fixed_region) << i;
    EXPECT_EQ(s[i].weight, Eigen::Vector2d(0.5, 0.5)) << i;
    EXPECT_EQ(s[i].feet[0].landing, 0) << i;
    EXPECT_EQ(s[i].feet[1].landing, 1) << i;
    EXPECT_EQ(s[i].velocity_reference, Eigen::Vector2d::Zero()) << i;
  }
}

class HerdtHorizons : public ::testing::TestWithParam<std::string> {};

TEST_P(HerdtHorizons, EveryQpIsOptimalWithTheZmpAndTheLandingsInTheirRegions) {
  const Scenario scenario = test::shipped_scenario(GetParam());
  const HerdtOptions options;
  const RecordedHerdtPlan run = plan_herdt_recorded(options, scenario.initial, scenario.steps);
  ASSERT_FALSE(run.qps.empty());
  int footsteps = 0;
  for (const RecordedHerdtQp& r : run.qps) {
    SCOPED_TRACE(fmt::format("interval {} period {}", r.interval, r.period));
    ASSERT_EQ(r.status, SolveStatus::Solved);
    const test::KktResiduals kkt = test::kkt_residuals(r.qp, r.solution, Eigen::VectorXd(0), r.multipliers);
    EXPECT_LT(kkt.stationarity, 1e-10 * (1.0 + r.qp.g.cwiseAbs().maxCoeff()));
    EXPECT_LT(kkt.primal, 1e-9);
    EXPECT_EQ(kkt.dual, 0.0);
    EXPECT_LT(kkt.complementarity, 1e-12);
    for (std::size_t k = 0; k < r.sample_depth.size(); ++k) {
      EXPECT_GE(r.sample_depth[k], options.margin - 1e-9) << k;
      EXPECT_GE(r.guard_depth[k], options.margin - 1e-9) << k;
    }
    for (double d : r.landing_depth) EXPECT_GE(d, -1e-9);
    footsteps += static_cast<int>(r.footsteps.size());
  }
  EXPECT_GT(footsteps, 0) << "no QP decided a footstep";
  // The QPs observed are the ones applied: the plan's ZMP at each QP's first sample is the QP's,
  // and each interval lands where its last QP put the step (if one decided it).
  for (std::size_t q = 0; q < run.qps.size(); ++q) {
    const RecordedHerdtQp& r = run.qps[q];
    const IntervalPlan& plan = run.plans[static_cast<std::size_t>(r.interval)];
    const double period = plan.T / static_cast<double>(plan.axes[0].trajectory.pieces().size());
    EXPECT_LT((plan.sample((r.period + 1) * period).zmp - r.first_zmp).cwiseAbs().maxCoeff(), 1e-9);
    const bool last = q + 1 == run.qps.size() || run.qps[q + 1].interval != r.interval;
    if (!last || plan.command.foot == StepFoot::Stay) continue;
    for (std::size_t v = 0; v < r.footsteps.size(); ++v) {
      if (r.footstep_commands[v] != 0) continue;
      EXPECT_EQ(plan.feet_end.of(plan.command.foot).head<2>(), r.footsteps[v]) << "interval " << r.interval;
      EXPECT_EQ(plan.swing.target, plan.feet_end.of(plan.command.foot));
    }
  }
}

INSTANTIATE_TEST_SUITE_P(Scenarios, HerdtHorizons, ::testing::Values("walk-forward", "walk-long", "side-step",
                                                                     "start-stop", "step-variation"),
                         [](const auto& param_info) {
                           std::string name = param_info.param;
                           for (char& ch : name) ch = std::isalnum(static_cast<unsigned char>(ch)) ? ch : '_';
                           return name;
                         });

// The first step of the forward walk (the left foot, from the right one), replanned in its single
// support (t = 0.3 s, 0.2 s before touchdown) from the planned state with the COM velocity changed
// by `push`: the landing the planner chooses, inside the kinematic polygon.
Eigen::Vector2d landing_after(const Eigen::Vector2d& push) {
  const Scenario scenario = test::shipped_scenario("walk-forward");
  const HerdtPlanner planner(settings(), HerdtOptions{});
  auto workspace = planner.make_workspace();
  IntervalPlan plan;
  planner.plan({scenario.initial, scenario.steps}, *workspace, plan);
  constexpr double t = 0.3;
  EXPECT_GT(t, plan.lift_off_time);
  const PlanSample at = plan.sample(t);
  PlannerState pushed;
  pushed.com.position = at.com;
  pushed.com.velocity = at.com_velocity;
  pushed.com.velocity.head<2>() += push;
  pushed.com_acceleration = at.com_acceleration.head<2>();
  pushed.feet = scenario.initial.feet;
  std::vector<StepCommand> rest = scenario.steps;
  rest[0].T = plan.T - t;
  planner.plan({pushed, rest}, *workspace, plan);
  EXPECT_EQ(plan.diagnostics.status, SolveStatus::Solved);
  const Eigen::Vector2d landing = plan.feet_end.left.head<2>();
  const auto region = planner.landing_region(StepFoot::Left, pushed.feet.right.head<2>());
  EXPECT_GE(region->signed_distance(landing), -1e-9) << landing.transpose();
  return landing;
}

TEST(HerdtPlanner, APushOfTheStateMovesTheLandingThatWay) {
  const Eigen::Vector2d still = landing_after(Eigen::Vector2d::Zero());
  const Eigen::Vector2d left = landing_after(Eigen::Vector2d(0.0, 0.1));
  const Eigen::Vector2d right = landing_after(Eigen::Vector2d(0.0, -0.1));
  const Eigen::Vector2d ahead = landing_after(Eigen::Vector2d(0.1, 0.0));
  const Eigen::Vector2d behind = landing_after(Eigen::Vector2d(-0.1, 0.0));
  std::cout << fmt::format("walk-forward's first landing (left foot), replanned 0.2 s before touchdown with the COM "
                           "velocity changed by 0.1 m/s: none ({:.4f}, {:.4f}); left ({:.4f}, {:.4f}); right ({:.4f}, "
                           "{:.4f}); forward ({:.4f}, {:.4f}); backward ({:.4f}, {:.4f})\n",
                           still.x(), still.y(), left.x(), left.y(), right.x(), right.y(), ahead.x(), ahead.y(),
                           behind.x(), behind.y());
  EXPECT_GT(left.y() - still.y(), 0.03);
  EXPECT_GT(ahead.x() - still.x(), 0.005);
  EXPECT_LT(behind.x() - still.x(), -0.005);
  // A push toward the support foot would need a crossing step: the landing stays at the inner edge.
  EXPECT_LE(right.y(), still.y() + 1e-12);
}

// The mean COM velocity over the walk's steady steps (intervals 2 .. 11 of walk-long, 7 s).
Eigen::Vector2d steady_mean_velocity(const RecordedHerdtPlan& run) {
  const IntervalPlan& first = run.plans[2];
  const IntervalPlan& last = run.plans[11];
  double duration = 0.0;
  for (std::size_t k = 2; k <= 11; ++k) duration += run.plans[k].T;
  const Eigen::Vector2d from = first.sample(0.0).com.head<2>();
  const Eigen::Vector2d to = last.sample(last.T).com.head<2>();
  return (to - from) / duration;
}

TEST(HerdtPlanner, TracksTheVelocityReferenceOnALongWalk) {
  const Scenario walk = test::shipped_scenario("walk-long");  // 5 cm steps of 0.7 s: 71.4 mm/s
  const RecordedHerdtPlan queue = plan_herdt_recorded(HerdtOptions{}, walk.initial, walk.steps);
  const Eigen::Vector2d reference(0.05 / 0.7, 0.0);
  const Eigen::Vector2d mean = steady_mean_velocity(queue);
  // Fed in: 0.1 m/s, faster than the queue's steps (the landings must lengthen to 7 cm).
  const ConstantVelocity fed(Eigen::Vector2d(0.1, 0.0));
  const RecordedHerdtPlan faster = plan_herdt_recorded(HerdtOptions{}, walk.initial, walk.steps, &fed);
  const Eigen::Vector2d fast_mean = steady_mean_velocity(faster);
  std::cout << fmt::format("walk-long, steady steps: mean COM velocity ({:.4f}, {:.4f}) m/s for the queue's "
                           "({:.4f}, 0); ({:.4f}, {:.4f}) for 0.1 m/s fed in\n",
                           mean.x(), mean.y(), reference.x(), fast_mean.x(), fast_mean.y());
  // Within 5 % (measured: 0.4 % for the queue's, 3.1 % below the 0.1 m/s fed in, where the ZMP
  // term holds the ZMP nearer the feet than the velocity alone would), no sideways drift.
  EXPECT_NEAR(mean.x(), reference.x(), 0.05 * reference.x());
  EXPECT_NEAR(mean.y(), 0.0, 0.002);
  EXPECT_NEAR(fast_mean.x(), 0.1, 0.05 * 0.1);
  EXPECT_NEAR(fast_mean.y(), 0.0, 0.002);
  for (const IntervalPlan& p : faster.plans) EXPECT_EQ(p.diagnostics.status, SolveStatus::Solved);
}

TEST(HerdtPlanner, LandsOnTheCommandWhereNoSampleWeighsTheLanding) {
  // The step variation: the left foot steps again before it bears weight, so no QP decides where
  // it lands: on the command's target (inside the polygon).
  const Scenario variation = test::shipped_scenario("step-variation");
  const RecordedHerdtPlan run = plan_herdt_recorded(HerdtOptions{}, variation.initial, variation.steps);
  for (std::size_t k = 0; k + 1 < 6; ++k) {
    EXPECT_EQ(run.plans[k].feet_end.left, variation.steps[k].target) << k;
  }
}

TEST(HerdtPlanner, RefusesOptionsOutsideTheirRangesAndAnEmptyPolygon) {
  const auto refuses = [](auto change) {
    HerdtOptions o;
    change(o);
    EXPECT_THROW(HerdtPlanner(settings(), o), std::invalid_argument);
  };
  refuses([](HerdtOptions& o) { o.horizon_steps = 1; });
  refuses([](HerdtOptions& o) { o.weights.jerk = 0.0; });
  refuses([](HerdtOptions& o) { o.weights.velocity = -1.0; });
  refuses([](HerdtOptions& o) { o.reach.backward = -0.01; });
  refuses([](HerdtOptions& o) { o.margin = std::nan(""); });
  HerdtOptions narrow;
  narrow.reach.outward = settings().sole.width + narrow.reach.clearance;  // no lateral room
  try {
    HerdtPlanner planner(settings(), narrow);
    ADD_FAILURE() << "accepted";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("reach.outward"), std::string::npos) << e.what();
  }
  EXPECT_THROW(default_registries().planners.create("mpc-herdt", settings(), OptionValues({{"horizon_steps", 1.0}})),
               OptionError);
}

TEST(HerdtPlanner, TheLandingRegionIsTheReachRectangleOnTheKickingSide) {
  const HerdtOptions o;
  const HerdtPlanner planner(settings(), o);
  const Eigen::Vector2d support(0.3, -0.05);
  const SupportRegion left = *planner.landing_region(StepFoot::Left, support);
  const SupportRegion right = *planner.landing_region(StepFoot::Right, support);
  const double inner = settings().sole.width + o.reach.clearance;
  EXPECT_NEAR(left.signed_distance(support + Eigen::Vector2d(0.0, 0.5 * (inner + o.reach.outward))),
              0.5 * (o.reach.outward - inner), 1e-12);
  EXPECT_TRUE(left.contains(support + Eigen::Vector2d(o.reach.forward - 1e-9, inner + 1e-9)));
  EXPECT_FALSE(left.contains(support + Eigen::Vector2d(0.0, inner - 1e-6)));  // crossing
  EXPECT_FALSE(left.contains(support + Eigen::Vector2d(-o.reach.backward - 1e-6, 0.1)));
  EXPECT_TRUE(right.contains(support + Eigen::Vector2d(-o.reach.backward + 1e-9, -o.reach.outward + 1e-9)));
  EXPECT_FALSE(right.contains(support + Eigen::Vector2d(0.0, 0.1)));
  EXPECT_FALSE(planner.landing_region(StepFoot::Stay, support).has_value());
}

}  // namespace
}  // namespace pedilab

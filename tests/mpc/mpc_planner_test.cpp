// mpc against its papers' properties: every horizon QP of a walk satisfies the KKT conditions and
// predicts a ZMP inside every support polygon of its horizon (at the samples, with the margin), the
// QPs observed are the ones the plan applies, the state (the COM acceleration) carries across
// seams, intervals that are no multiple of the period work, warm starts change the work and not the
// result, and a QP that is not solved is reported. Also the pieces: the cart-table prediction and
// the support schedule (whose reference is preview's).
#include <gtest/gtest.h>

#include <iostream>
#include <memory>
#include <random>

#include <fmt/format.h>

#include "baselines/mpc/cart_table_prediction.hpp"
#include "baselines/mpc/mpc_planner.hpp"
#include "baselines/mpc/support_schedule.hpp"
#include "baselines/preview/footstep_reference.hpp"
#include "core/planning/plan_sequence.hpp"
#include "experiments/registry/default_registries.hpp"
#include "tests/baselines/forward_walk.hpp"
#include "tests/mpc/horizon_recorder.hpp"
#include "tests/mpc/random_qp.hpp"
#include "tests/support/robot_settings.hpp"
#include "tests/support/scenarios.hpp"
#include "experiments/scenario/scenario.hpp"

namespace pedilab {
namespace {

const PlannerSettings& settings() { return test::robot_planner_settings(); }

using test::plan_recorded;
using test::RecordedPlan;
using test::RecordedQp;

TEST(CartTablePrediction, PredictsWhatTheModelDoes) {
  std::mt19937_64 rng(4);
  std::normal_distribution<double> normal(0.0, 1.0);
  CartTablePrediction p;
  const int N = 12;
  p.compute(0.08, 5.8, N);
  Eigen::Vector3d X0(normal(rng), normal(rng), normal(rng));
  Eigen::VectorXd U(N);
  for (int k = 0; k < N; ++k) U(k) = 10.0 * normal(rng);
  const Eigen::VectorXd Z = p.zmp_state * X0 + p.zmp_jerk * U;
  const Eigen::VectorXd V = p.velocity_state * X0 + p.velocity_jerk * U;
  Eigen::Vector3d X = X0;
  for (int k = 0; k < N; ++k) {
    X = p.A * X + p.B * U(k);
    EXPECT_NEAR(Z(k), X(0) - X(2) / (5.8 * 5.8), 1e-12) << k;
    EXPECT_NEAR(V(k), X(1), 1e-12) << k;
  }
  EXPECT_EQ(p.zmp_jerk(0, 1), 0.0);  // causal
}

TEST(SupportSchedule, FollowsTheQueueWithPreviewsReference) {
  const auto commands = test::forward_walk();  // T = 0.7 s, 4 steps then 3 S
  const Feet feet = test::standing_start().feet;
  const double period = 0.01, share = 0.2;
  const int count = 7 * 70 + 100;
  std::vector<SupportSample> s;
  sample_support_schedule(feet, commands, settings().sole, period, count, share, false, s);
  std::array<std::vector<double>, 2> preview;
  sample_footstep_reference(feet, commands, period, share, count + 1, preview);
  for (int i = 0; i < count; ++i) {
    const double t = s[static_cast<std::size_t>(i)].time;
    ASSERT_NEAR(t, (i + 1) * period, 1e-15);
    const bool on_a_boundary = std::abs(t / 0.7 - std::round(t / 0.7)) < 1e-6;
    if (on_a_boundary) continue;  // there the ending command's value (preview takes the next one's)
    const auto k = static_cast<std::size_t>(i);
    EXPECT_NEAR(s[k].zmp_reference.x(), preview[0][k + 1], 1e-12) << t;
    EXPECT_NEAR(s[k].zmp_reference.y(), preview[1][k + 1], 1e-12) << t;
  }
  const auto at = [&](double t) -> const SupportSample& {
    return s[static_cast<std::size_t>(std::lround(t / period)) - 1];
  };
  const SupportRegion hull = SupportRegion::hull_of_soles(feet.left.head<2>(), feet.right.head<2>(), settings().sole);
  const SupportRegion right_sole = SupportRegion::sole(feet.right.head<2>(), settings().sole);
  const SupportRegion left_landed = SupportRegion::sole(Eigen::Vector2d(0.05, 0.047), settings().sole);
  // Interval 0 (L kicks): the hull until 0.14 s, then the right sole, through its end at 0.7 s.
  EXPECT_EQ(at(0.13).polygon.count, 4);
  EXPECT_NEAR(at(0.13).polygon.depth(Eigen::Vector2d(0.0, 0.0)), hull.signed_distance({0.0, 0.0}), 1e-15);
  for (double t : {0.14, 0.5, 0.7}) {
    EXPECT_NEAR(at(t).polygon.depth(Eigen::Vector2d(0.0, -0.047)), right_sole.signed_distance({0.0, -0.047}), 1e-15)
        << t;
    EXPECT_LT(at(t).polygon.depth(Eigen::Vector2d(0.0, 0.0)), 0.0) << t;
  }
  // Interval 1 (R kicks): the staggered hull (6 edges), then the landed left sole.
  EXPECT_EQ(at(0.75).polygon.count, 6);
  EXPECT_GT(at(0.75).polygon.depth(Eigen::Vector2d(0.025, 0.0)), 0.0);
  EXPECT_NEAR(at(0.9).polygon.depth(Eigen::Vector2d(0.05, 0.047)), left_landed.signed_distance({0.05, 0.047}), 1e-15);
  // Velocity reference: the feet's midpoint moves 2.5 cm in the first step, 5 cm in the next.
  EXPECT_NEAR(at(0.3).velocity_reference.x(), 0.025 / 0.7, 1e-15);
  EXPECT_NEAR(at(1.0).velocity_reference.x(), 0.05 / 0.7, 1e-15);
  EXPECT_NEAR(at(1.0).velocity_reference.y(), 0.0, 1e-15);
  // The stops and beyond the queue: the final stance's hull, the COM target, at rest.
  for (double t : {3.0, 5.5}) {
    EXPECT_EQ(at(t).zmp_reference, Eigen::Vector2d(0.20, 0.0)) << t;
    EXPECT_EQ(at(t).velocity_reference, Eigen::Vector2d::Zero()) << t;
    EXPECT_GT(at(t).polygon.depth(Eigen::Vector2d(0.20, 0.0)), 0.03) << t;
  }
}

// The defaults, and weights under which the polygons bind often: a sluggish ZMP (jerk weight 1e-3)
// and Herdt et al.'s velocity tracking with no ZMP reference, which drives the ZMP to the edges.
struct OptionCase {
  const char* name;
  MpcOptions options;
  bool expect_active_rows;
};

std::vector<OptionCase> option_cases() {
  MpcOptions sluggish;
  sluggish.weights.jerk = 1e-3;
  MpcOptions velocity_only;
  velocity_only.weights = {.jerk = 1e-6, .zmp = 0.0, .velocity = 1.0};
  MpcOptions wide_margin;
  wide_margin.margin = 0.025;
  return {{"defaults", MpcOptions{}, false}, {"sluggish_zmp", sluggish, true},
          {"velocity_tracking", velocity_only, true}, {"margin_25mm", wide_margin, false}};
}

struct ScenarioCase {
  OptionCase options;
  std::string scenario;
};

void PrintTo(const ScenarioCase& c, std::ostream* os) { *os << c.options.name << " on " << c.scenario; }

std::vector<ScenarioCase> scenario_cases() {
  std::vector<ScenarioCase> out;
  for (const OptionCase& o : option_cases()) {
    for (const auto& path : test::shipped_scenarios()) out.push_back({o, path.stem().string()});
  }
  return out;
}

class MpcHorizons : public ::testing::TestWithParam<ScenarioCase> {};

TEST_P(MpcHorizons, EveryQpIsOptimalAndKeepsTheZmpInEveryPolygonOfItsHorizon) {
  const ScenarioCase& c = GetParam();
  const Scenario scenario = test::shipped_scenario(c.scenario);
  const RecordedPlan run = plan_recorded(c.options.options, scenario.initial, scenario.steps);
  ASSERT_FALSE(run.qps.empty());
  int active = 0;
  for (const RecordedQp& r : run.qps) {
    SCOPED_TRACE(fmt::format("interval {} period {}", r.interval, r.period));
    ASSERT_EQ(r.status, SolveStatus::Solved);
    const test::KktResiduals kkt = test::kkt_residuals(r.qp, r.solution, Eigen::VectorXd(0), r.multipliers);
    EXPECT_LT(kkt.stationarity, 1e-10 * (1.0 + r.qp.g.cwiseAbs().maxCoeff()));
    EXPECT_LT(kkt.primal, 1e-9);
    EXPECT_EQ(kkt.dual, 0.0);
    EXPECT_LT(kkt.complementarity, 1e-12);
    for (std::size_t k = 0; k < r.sample_depth.size(); ++k) {
      EXPECT_GE(r.sample_depth[k], c.options.options.margin - 1e-9) << "sample at " << r.sample_time[k] << " s";
    }
    active += static_cast<int>((r.multipliers.array() > 0.0).count());
  }
  if (c.options.expect_active_rows) {
    EXPECT_GT(active, 0) << "no polygon ever bound: the check is vacuous";
  }
  // The QPs observed are the ones applied: the plan's ZMP at each QP's first sample is the QP's.
  for (const RecordedQp& r : run.qps) {
    const IntervalPlan& plan = run.plans[static_cast<std::size_t>(r.interval)];
    const double t = (r.period + 1) * r.period_length;
    EXPECT_LT((plan.sample(t).zmp - r.first_zmp).cwiseAbs().maxCoeff(), 1e-9) << r.interval << " " << r.period;
  }
}

INSTANTIATE_TEST_SUITE_P(Scenarios, MpcHorizons, ::testing::ValuesIn(scenario_cases()), [](const auto& param_info) {
  std::string name = std::string(param_info.param.options.name) + "_" + param_info.param.scenario;
  for (char& ch : name) ch = std::isalnum(static_cast<unsigned char>(ch)) ? ch : '_';
  return name;
});

// Between two samples the cubic ZMP is held by neither: how much of the margin it loses there,
// against the polygon of the period's end sample (or of its start where the phase changes within
// the period, whichever contains it deeper), on every shipped scenario.
double largest_loss_between_samples(const MpcOptions& options, std::string& where) {
  double worst = 0.0;
  for (const auto& path : test::shipped_scenarios()) {
    const Scenario scenario = load_scenario(path);
    const RecordedPlan run = plan_recorded(options, scenario.initial, scenario.steps);
    const HalfPlanes* previous = nullptr;
    for (const RecordedQp& r : run.qps) {
      const IntervalPlan& plan = run.plans[static_cast<std::size_t>(r.interval)];
      const HalfPlanes* start = r.period > 0 || r.interval > 0 ? previous : nullptr;
      constexpr int kDense = 200;
      for (int i = 0; i <= kDense; ++i) {
        const double t = (r.period + static_cast<double>(i) / kDense) * r.period_length;
        const Eigen::Vector2d zmp = plan.sample(t).zmp;
        const double depth = std::max(r.first_polygon.depth(zmp), start ? start->depth(zmp) : -1.0);
        if (options.margin - depth > worst) {
          worst = options.margin - depth;
          where = fmt::format("{} interval {} at t = {:.4f} s", path.stem().string(), r.interval, t);
        }
      }
      previous = &r.first_polygon;
    }
  }
  return worst;
}

// The registration declares the loss (ZmpConstraintTrait::between_samples) for the formulation:
// it must bound the loss with the defaults and with weights that make the polygons bind, and the
// default margin must cover it (the ZMP then never crosses an edge of its polygons).
TEST(MpcPlanner, BetweenSamplesTheZmpLosesLessOfTheMarginThanDeclared) {
  const ZmpConstraintTrait& trait = *default_registries().planners.at("mpc").traits.zmp_constraint;
  EXPECT_EQ(trait.margin, MpcOptions{}.margin);
  EXPECT_EQ(trait.margin_option, "margin");
  for (const OptionCase& c : option_cases()) {
    std::string where;
    const double loss = largest_loss_between_samples(c.options, where);
    std::cout << fmt::format("{}: the largest loss of the {} mm margin between samples: {:.3f} mm ({})\n", c.name,
                             1e3 * c.options.margin, 1e3 * loss, where);
    EXPECT_LE(loss, trait.between_samples) << c.name << ": " << where;
    EXPECT_LT(loss, MpcOptions{}.margin) << c.name << ": " << where;
  }
}

TEST(MpcPlanner, CarriesTheComAccelerationAcrossSeams) {
  const auto commands = test::forward_walk();
  const RecordedPlan run = plan_recorded(MpcOptions{}, test::standing_start(), commands);
  EXPECT_EQ(run.plans.front().sample(0.0).com_acceleration.head<2>(), Eigen::Vector2d::Zero());  // standing
  for (std::size_t k = 0; k + 1 < run.plans.size(); ++k) {
    const IntervalPlan& a = run.plans[k];
    const IntervalPlan& b = run.plans[k + 1];
    ASSERT_EQ(a.diagnostics.status, SolveStatus::Solved);
    // The same omega on both sides (one COM height): the acceleration and the ZMP are continuous.
    const Eigen::Vector3d jump = a.sample(a.T).com_acceleration - b.sample(0.0).com_acceleration;
    EXPECT_LT(jump.head<2>().cwiseAbs().maxCoeff(), 1e-9) << k;
    EXPECT_LT((a.sample(a.T).zmp - b.sample(0.0).zmp).cwiseAbs().maxCoeff(), 1e-12) << k;
  }
  // Without the carried acceleration the next interval would start with the ZMP under the COM.
  PlannerState cut = run.plans[1].end_state();
  const PlannerState carried = cut;
  cut.com_acceleration.reset();
  const MpcPlanner planner(settings(), MpcOptions{});
  auto ws = planner.make_workspace();
  IntervalPlan with, without;
  planner.plan({carried, std::span(commands).subspan(2)}, *ws, with);
  planner.plan({cut, std::span(commands).subspan(2)}, *ws, without);
  EXPECT_LT((with.sample(0.0).zmp - run.plans[1].sample(run.plans[1].T).zmp).norm(), 1e-12);
  EXPECT_LT((without.sample(0.0).zmp - cut.com.position.head<2>()).norm(), 1e-15);
}

TEST(MpcPlanner, PlansIntervalsThatAreNoMultipleOfThePeriod) {
  std::vector<StepCommand> commands = test::forward_walk();
  const std::array<double, 7> lengths{0.55, 0.74, 0.66, 0.5, 0.33, 0.26, 0.04};
  for (std::size_t k = 0; k < commands.size(); ++k) commands[k].T = lengths[k];
  const RecordedPlan run = plan_recorded(MpcOptions{}, test::standing_start(), commands);
  for (std::size_t k = 0; k < run.plans.size(); ++k) {
    const IntervalPlan& plan = run.plans[k];
    ASSERT_EQ(plan.diagnostics.status, SolveStatus::Solved) << k;
    const int M = MpcPlanner::periods_in(plan.T, 0.1);
    EXPECT_EQ(M, std::max(1, static_cast<int>(std::lround(lengths[k] / 0.1)))) << k;
    ASSERT_EQ(plan.axes[0].trajectory.pieces().size(), static_cast<std::size_t>(M)) << k;
    EXPECT_NEAR(plan.axes[0].trajectory.pieces().back().t0, plan.T - plan.T / M, 1e-15) << k;
    // The ZMP at T is the last QP's first sample: inside the support sole by the margin.
    EXPECT_GE(plan.support_region(plan.T, settings().sole).signed_distance(plan.sample(plan.T).zmp), 0.005 - 1e-9) << k;
  }
  for (const RecordedQp& r : run.qps) {
    EXPECT_NEAR(r.period_length, lengths[static_cast<std::size_t>(r.interval)] /
                                     MpcPlanner::periods_in(lengths[static_cast<std::size_t>(r.interval)], 0.1),
                1e-15);
  }
}

// The planner's warm starts against cold solves of the same QPs: the same jerks, fewer iterations.
TEST(MpcPlanner, WarmStartsSaveIterationsNotAccuracy) {
  for (const OptionCase& c : option_cases()) {
    const Scenario scenario = test::shipped_scenario("walk-long");
    const RecordedPlan run = plan_recorded(c.options, scenario.initial, scenario.steps);
    DenseQpSolver cold({2 * c.options.horizon_steps, 0, 8 * c.options.horizon_steps});
    long warm_iterations = 0, cold_iterations = 0;
    for (const RecordedQp& r : run.qps) {
      ASSERT_TRUE(cold.set_hessian(r.qp.H));
      ASSERT_EQ(cold.solve(r.qp.g, r.qp.A_in, r.qp.b_in), SolveStatus::Solved);
      EXPECT_LT((cold.solution() - r.solution).cwiseAbs().maxCoeff(), 1e-9 * (1.0 + r.solution.cwiseAbs().maxCoeff()));
      warm_iterations += r.iterations;
      cold_iterations += cold.iterations();
    }
    std::cout << fmt::format("{}: walk-long, {} horizon QPs: {} active-set iterations warm, {} cold\n", c.name,
                             run.qps.size(), warm_iterations, cold_iterations);
    EXPECT_LE(warm_iterations, cold_iterations) << c.name;
    if (c.expect_active_rows) {
      EXPECT_LT(warm_iterations, cold_iterations) << c.name;
    }
  }
}

TEST(MpcPlanner, ReportsAHorizonItCannotSolve) {
  // A margin wider than half the sole: the support sole has no admissible point.
  MpcOptions impossible;
  impossible.margin = 0.04;
  const RecordedPlan run = plan_recorded(impossible, test::standing_start(), test::forward_walk());
  EXPECT_EQ(run.plans.front().diagnostics.status, SolveStatus::Infeasible);
  EXPECT_TRUE(run.plans.front().axes[0].trajectory.coefficients_finite());
  // Too few iterations for the active rows of a sluggish ZMP.
  MpcOptions hurried;
  hurried.weights.jerk = 1e-3;
  hurried.max_iterations = 1;
  const RecordedPlan limited = plan_recorded(hurried, test::standing_start(), test::forward_walk());
  bool limit_reported = false;
  for (const IntervalPlan& p : limited.plans) limit_reported |= p.diagnostics.status == SolveStatus::IterationLimit;
  EXPECT_TRUE(limit_reported);
}

TEST(MpcPlanner, RefusesOptionsOutsideTheirRanges) {
  const auto refuses = [](auto change) {
    MpcOptions o;
    change(o);
    EXPECT_THROW(MpcPlanner(settings(), o), std::invalid_argument);
  };
  refuses([](MpcOptions& o) { o.horizon_steps = 0; });
  refuses([](MpcOptions& o) { o.period = 0.0; });
  refuses([](MpcOptions& o) { o.weights.jerk = 0.0; });
  refuses([](MpcOptions& o) { o.weights.zmp = -1.0; });
  refuses([](MpcOptions& o) { o.double_support_share = 1.5; });
  refuses([](MpcOptions& o) { o.margin = std::nan(""); });
  EXPECT_THROW(default_registries().planners.create("mpc", settings(), OptionValues({{"horizon_steps", 0.0}})),
               OptionError);
}

}  // namespace
}  // namespace pedilab

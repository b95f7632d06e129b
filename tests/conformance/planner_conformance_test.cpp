// One conformance suite for every registered planner (instantiated over the registry, so a new
// planner is tested the moment it registers) on every shipped scenario: no NaN, the initial state
// of every interval met exactly, every interval an exact solution of eq. (3) with its own ZMP,
// deterministic output, bad commands refused, and for planners that declare the trait, the LIPM
// ZMP inside the support region between samples too.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <map>
#include <memory>
#include <stdexcept>
#include <string>

#include "core/planning/trajectory_sampling.hpp"
#include "experiments/plan/plan_runner.hpp"
#include "experiments/registry/default_registries.hpp"
#include "tests/support/lipm_integration.hpp"
#include "tests/support/registry_cases.hpp"
#include "tests/support/robot_settings.hpp"
#include "tests/support/scenarios.hpp"

namespace pedilab {
namespace {

struct Case {
  std::string planner;
  std::filesystem::path scenario;
};

void PrintTo(const Case& c, std::ostream* os) { *os << c.planner << " on " << c.scenario.stem().string(); }

std::vector<Case> all_cases() {
  std::vector<Case> cases;
  for (const auto& name : default_registries().planners.names()) {
    for (const auto& scenario : test::shipped_scenarios()) cases.push_back({name, scenario});
  }
  return cases;
}

// One plan per (planner, scenario) and process, shared by the case's tests (run one process per
// executable, the slow planners would otherwise plan each scenario five times). The tests read it;
// IsDeterministic replans with its used workspace, which is what that test is about.
struct PlannedCase {
  Scenario scenario;
  std::unique_ptr<const Planner> planner;
  std::unique_ptr<PlannerWorkspace> workspace;
  PlanRun run;
};

PlannedCase& planned_case(const Case& c) {
  static std::map<std::string, std::unique_ptr<PlannedCase>> cache;
  std::unique_ptr<PlannedCase>& slot = cache[c.planner + "|" + c.scenario.string()];
  if (!slot) {
    auto p = std::make_unique<PlannedCase>();
    p->scenario = load_scenario(c.scenario);
    p->planner = default_registries().planners.create(c.planner, test::robot_planner_settings());
    p->workspace = p->planner->make_workspace();
    p->run = run_plan(c.planner, *p->planner, *p->workspace, p->scenario);
    slot = std::move(p);
  }
  return *slot;
}

class Conformance : public ::testing::TestWithParam<Case> {
 protected:
  void SetUp() override {
    PlannedCase& planned = planned_case(GetParam());
    scenario_ = planned.scenario;
    planner_ = planned.planner.get();
    workspace_ = planned.workspace.get();
    run_ = planned.run;
  }
  PlannerSettings settings_ = test::robot_planner_settings();
  Scenario scenario_;
  const Planner* planner_ = nullptr;
  PlannerWorkspace* workspace_ = nullptr;
  PlanRun run_;
};

TEST_P(Conformance, EveryIntervalIsSolvedAndFinite) {
  std::vector<TimedSample> samples;
  sample_plans(run_.plans, 0.002, settings_.sole, samples);
  for (const TimedSample& s : samples) {
    ASSERT_TRUE(s.plan.com.allFinite() && s.plan.com_velocity.allFinite() && s.plan.zmp.allFinite() &&
                s.plan.feet.left.allFinite() && s.plan.feet.right.allFinite())
        << "t = " << s.t;
  }
  for (std::size_t k = 0; k < run_.plans.size(); ++k) {
    EXPECT_EQ(run_.plans[k].diagnostics.status, SolveStatus::Solved)
        << "interval " << k << ": " << run_.plans[k].diagnostics.detail;
  }
}

TEST_P(Conformance, MeetsTheInitialStateOfEveryIntervalExactly) {
  PlannerState expected = scenario_.initial;
  for (std::size_t k = 0; k < run_.plans.size(); ++k) {
    const IntervalPlan& plan = run_.plans[k];
    for (std::size_t a = 0; a < 2; ++a) {
      const AxisSample s = plan.axes[a].trajectory.evaluate(0.0);
      EXPECT_NEAR(s.position, expected.com.position(a), 1e-12) << "interval " << k << " axis " << a;
      EXPECT_NEAR(s.velocity, expected.com.velocity(a), 1e-11) << "interval " << k << " axis " << a;
    }
    expected = plan.end_state();
  }
}

TEST_P(Conformance, EveryIntervalSatisfiesTheModelWithItsOwnZmp) {
  for (std::size_t k = 0; k < run_.plans.size(); ++k) {
    const IntervalPlan& plan = run_.plans[k];
    for (std::size_t a = 0; a < 2; ++a) {
      const AxisTrajectory& trajectory = plan.axes[a].trajectory;
      const auto reached = test::integrate_lipm(trajectory, plan.start.com.position(a),
                                                plan.start.com.velocity(a));
      const AxisSample end = trajectory.evaluate(plan.T);
      EXPECT_NEAR(reached.position, end.position, 1e-7) << "interval " << k << " axis " << a;
      EXPECT_NEAR(reached.velocity, end.velocity, 1e-7) << "interval " << k << " axis " << a;
      EXPECT_NEAR(plan.axes[a].planned.com_end, end.position, 1e-12);
      EXPECT_NEAR(plan.axes[a].planned.velocity_end, end.velocity, 1e-12);
      EXPECT_NEAR(plan.axes[a].planned.zmp_start, trajectory.zmp(0.0), 1e-12);
    }
  }
}

TEST_P(Conformance, IsDeterministic) {
  // Whatever the workspace planned before (the experiment runner reuses workspaces across
  // points), the same request gives the same plan: replan with the used workspace.
  const PlanRun again = run_plan(GetParam().planner, *planner_, *workspace_, scenario_);
  ASSERT_EQ(again.plans.size(), run_.plans.size());
  for (std::size_t k = 0; k < run_.plans.size(); ++k) {
    for (std::size_t a = 0; a < 2; ++a) {
      for (double t : {0.0, 0.3 * run_.plans[k].T, run_.plans[k].T}) {
        const AxisSample x = run_.plans[k].axes[a].trajectory.evaluate(t);
        const AxisSample y = again.plans[k].axes[a].trajectory.evaluate(t);
        EXPECT_EQ(x.position, y.position);
        EXPECT_EQ(x.velocity, y.velocity);
        EXPECT_EQ(x.zmp, y.zmp);
      }
    }
    EXPECT_EQ(run_.plans[k].lift_off_time, again.plans[k].lift_off_time);
  }
}

TEST_P(Conformance, RefusesBadCommandsClearly) {
  auto workspace = planner_->make_workspace();
  IntervalPlan out;
  std::vector<StepCommand> commands = scenario_.steps;
  auto refused_key = [&](const PlannerState& state) -> std::string {
    try {
      planner_->plan({state, commands}, *workspace, out);
    } catch (const InvalidCommand& e) {
      return e.key();
    }
    return "(accepted)";
  };
  commands[0].T = -0.5;
  EXPECT_EQ(refused_key(scenario_.initial), "T");
  commands[0] = scenario_.steps[0];
  commands[0].beta = std::numeric_limits<double>::quiet_NaN();
  EXPECT_EQ(refused_key(scenario_.initial), "beta");
  commands[0] = scenario_.steps[0];
  commands[0].weights[1].q2 = 0.0;
  EXPECT_EQ(refused_key(scenario_.initial), "weights.y");
  commands[0] = scenario_.steps[0];
  PlannerState nan_state = scenario_.initial;
  nan_state.com.velocity.x() = std::numeric_limits<double>::quiet_NaN();
  EXPECT_EQ(refused_key(nan_state), "com");
  PlannerState underground = scenario_.initial;
  underground.com.position.z() = -0.1;
  EXPECT_EQ(refused_key(underground), "com");
  commands.clear();
  EXPECT_EQ(refused_key(scenario_.initial), "steps");
}

// The sole is the robot's: a planner configured without one (or with a bad setting) refuses at
// construction, naming the setting, instead of planning against a zero-size support region.
TEST(ConformanceSettings, EveryPlannerRefusesSettingsWithoutTheRobotsSole) {
  for (const std::string& name : default_registries().planners.names()) {
    SCOPED_TRACE(name);
    const auto refusal = [&](const PlannerSettings& settings) -> std::string {
      try {
        default_registries().planners.create(name, settings);
      } catch (const std::invalid_argument& e) {
        return e.what();
      }
      return "(accepted)";
    };
    EXPECT_THAT(refusal(PlannerSettings{}), ::testing::HasSubstr("sole.length"));
    PlannerSettings narrow = test::robot_planner_settings();
    narrow.sole.width = -0.01;
    EXPECT_THAT(refusal(narrow), ::testing::HasSubstr("sole.width"));
    PlannerSettings no_gravity = test::robot_planner_settings();
    no_gravity.gravity = std::numeric_limits<double>::quiet_NaN();
    EXPECT_THAT(refusal(no_gravity), ::testing::HasSubstr("gravity"));
    EXPECT_EQ(refusal(test::robot_planner_settings()), "(accepted)");
  }
}

// The planners that declare a hard support-region constraint (PlannerTraits::zmp_constraint).
std::vector<Case> constrained_cases() {
  std::vector<Case> cases;
  for (const Case& c : all_cases()) {
    if (test::planner_traits(c.planner).zmp_constraint) cases.push_back(c);
  }
  return cases;
}

class ConstrainedConformance : public Conformance {};

// Between the samples too: the trajectory is evaluated every 0.1 ms, far finer than any
// formulation's constraint samples (33 per interval for the spline planners, 2 ms apart at the
// shortest), so a crossing between them shows.
TEST_P(ConstrainedConformance, KeepsTheLipmZmpInTheSupportRegionBetweenSamplesToo) {
  const ZmpConstraintTrait& trait = *test::planner_traits(GetParam().planner).zmp_constraint;
  const double margin = trait.margin;  // the default options' margin
  constexpr double kDense = 1e-4;
  for (std::size_t k = 0; k < run_.plans.size(); ++k) {
    const IntervalPlan& plan = run_.plans[k];
    const auto steps = static_cast<int>(std::ceil(plan.T / kDense));
    double least = std::numeric_limits<double>::infinity(), least_t = 0.0;
    for (int i = 0; i <= steps; ++i) {
      const double t = plan.T * i / steps;
      const double m = plan.support_region(t, settings_.sole).signed_distance(plan.sample(t).zmp);
      if (m < least) least = m, least_t = t;
    }
    EXPECT_GE(least, -trait.between_samples - 1e-9) << "interval " << k << " at t = " << least_t;
    // The formulation's end constraint: the ZMP ends the interval `margin` inside its region.
    const double end = plan.support_region(plan.T, settings_.sole).signed_distance(plan.sample(plan.T).zmp);
    EXPECT_GE(end, margin - trait.between_samples - 1e-9) << "interval " << k << " end";
  }
}

// The empty instantiation of a suite is a failure (GoogleTest reports a suite instantiated over
// no values), so a trait no planner declares, or a registry that lost its planners, cannot pass
// unnoticed.
TEST(ConformanceCoverage, EverySuiteRunsOverTheRegisteredPlanners) {
  EXPECT_FALSE(all_cases().empty());
  EXPECT_FALSE(constrained_cases().empty()) << "no planner declares a hard ZMP constraint";
}

std::string case_name(const ::testing::TestParamInfo<Case>& info) {
  std::string name = info.param.planner + "_" + info.param.scenario.stem().string();
  for (char& c : name) c = std::isalnum(static_cast<unsigned char>(c)) ? c : '_';
  return name;
}

INSTANTIATE_TEST_SUITE_P(Registry, Conformance, ::testing::ValuesIn(all_cases()), case_name);
INSTANTIATE_TEST_SUITE_P(Registry, ConstrainedConformance, ::testing::ValuesIn(constrained_cases()), case_name);

}  // namespace
}  // namespace pedilab

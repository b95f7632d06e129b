// One conformance suite for every registered planner (instantiated over the registry, so a new
// planner is tested the moment it registers) on every shipped scenario: no NaN, the initial state
// of every interval met exactly, every interval an exact solution of eq. (3) with its own ZMP,
// deterministic output, bad commands refused, every step landing on its command (or, for planners
// that choose footsteps, inside their landing region), and for planners that declare the trait, the
// LIPM ZMP inside the support region between samples too. The checks themselves are
// experiments/conformance/conformance_checks (also pedilab.check_planner in Python); each test
// here runs one of them and shows its failures.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <map>
#include <memory>
#include <stdexcept>
#include <string>

#include "experiments/conformance/conformance_checks.hpp"
#include "experiments/plan/plan_runner.hpp"
#include "experiments/registry/default_registries.hpp"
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

// Every planner on every shipped scenario, but a turning scenario for a planner whose traits say it
// does not turn (ConformanceTurning checks that it refuses it).
std::vector<Case> all_cases() {
  std::vector<Case> cases;
  for (const auto& name : default_registries().planners.names()) {
    for (const auto& scenario : test::shipped_scenarios()) {
      if (!test::planner_traits(name).turns && turns(load_scenario(scenario))) continue;
      cases.push_back({name, scenario});
    }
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

using ::testing::IsEmpty;

TEST_P(Conformance, EveryIntervalIsSolvedAndFinite) {
  EXPECT_THAT(check_finite_and_solved(run_, settings_.sole), IsEmpty());
}

TEST_P(Conformance, MeetsTheInitialStateOfEveryIntervalExactly) {
  EXPECT_THAT(check_initial_states(scenario_, run_), IsEmpty());
}

TEST_P(Conformance, EveryIntervalSatisfiesTheModelWithItsOwnZmp) {
  EXPECT_THAT(check_lipm_solution(run_), IsEmpty());
}

TEST_P(Conformance, IsDeterministic) {
  EXPECT_THAT(check_deterministic(*planner_, *workspace_, scenario_, run_), IsEmpty());
}

TEST_P(Conformance, RefusesBadCommandsClearly) {
  EXPECT_THAT(check_bad_commands_refused(*planner_, scenario_), IsEmpty());
}

TEST_P(Conformance, LandsOnTheCommandOrInsideItsLandingRegion) {
  EXPECT_THAT(check_landings(test::planner_traits(GetParam().planner), *planner_, run_), IsEmpty());
}

TEST(ConformanceTurning, EveryPlannerThatDoesNotTurnRefusesATurningStepNamingItsHeading) {
  int turning = 0;
  for (const auto& file : test::shipped_scenarios()) {
    const Scenario scenario = load_scenario(file);
    if (!turns(scenario)) continue;
    ++turning;
    for (const auto& entry : default_registries().planners.entries()) {
      if (entry.traits.turns) continue;
      const auto planner = entry.create(test::robot_planner_settings());
      const auto workspace = planner->make_workspace();
      EXPECT_THAT(check_turning_refused(*planner, *workspace, scenario), IsEmpty()) << entry.name << " on " << scenario.name;
    }
  }
  EXPECT_GE(turning, 1) << "no shipped scenario turns: every planner's turning goes unchecked";
}

TEST(ConformanceSettings, EveryPlannerRefusesSettingsWithoutTheRobotsSole) {
  for (const auto& entry : default_registries().planners.entries()) {
    EXPECT_THAT(check_settings_refused(entry, test::robot_planner_settings()), IsEmpty()) << entry.name;
  }
}

// The checks fail when they should: a trajectory that misses its initial state, one whose COM is
// not the LIPM's response to its ZMP, an unsolved interval, a ZMP that leaves the support, a
// landing off its command or outside the planner's landing region.
TEST(ConformanceChecks, FailOnBrokenPlans) {
  const Scenario scenario = test::shipped_scenario("walk-forward");
  const auto planner = default_registries().planners.create("bcr", test::robot_planner_settings());
  auto workspace = planner->make_workspace();
  PlanRun run = run_plan("bcr", *planner, *workspace, scenario);
  ASSERT_THAT(check_lipm_solution(run), IsEmpty());
  PlanRun shifted = run;
  AxisTrajectory& x = shifted.plans[2].axes[0].trajectory;
  std::vector<LipmPiece> pieces = x.pieces();
  pieces[0].C1 += 1e-6;  // the start moves by 1e-6 m and the end off the LIPM solution of the plan's start
  x.reset(x.omega(), x.duration());
  for (const LipmPiece& piece : pieces) x.add_piece(piece);
  EXPECT_THAT(check_initial_states(scenario, shifted), ::testing::SizeIs(::testing::Ge(1u)));
  EXPECT_THAT(check_lipm_solution(shifted), ::testing::SizeIs(::testing::Ge(1u)));
  PlanRun unsolved = run;
  unsolved.plans[1].diagnostics.status = SolveStatus::IterationLimit;
  EXPECT_THAT(check_finite_and_solved(unsolved, test::robot_planner_settings().sole), ::testing::SizeIs(1u));
  // bcr's relaxed ZMP leaves the sole by 1.3 mm on the step variation's outward kick (docs/results.md).
  const Scenario kick = test::shipped_scenario("step-variation");
  const PlanRun kicked = run_plan("bcr", *planner, *workspace, kick);
  EXPECT_THAT(check_zmp_in_support(ZmpConstraintTrait{}, kicked, test::robot_planner_settings().sole),
              ::testing::Not(IsEmpty()));
  // A landing 1 mm off the command, for a planner that does not choose footsteps: twice (the swing
  // goes to the command's target, the end feet do not); one chosen outside mpc-herdt's polygon.
  ASSERT_THAT(check_landings(test::planner_traits("bcr"), *planner, run), IsEmpty());
  PlanRun moved = run;
  moved.plans[0].feet_end.left.x() += 1e-3;
  EXPECT_THAT(check_landings(test::planner_traits("bcr"), *planner, moved), ::testing::SizeIs(2u));
  const auto herdt = default_registries().planners.create("mpc-herdt", test::robot_planner_settings());
  auto herdt_workspace = herdt->make_workspace();
  PlanRun chosen = run_plan("mpc-herdt", *herdt, *herdt_workspace, scenario);
  ASSERT_THAT(check_landings(test::planner_traits("mpc-herdt"), *herdt, chosen), IsEmpty());
  chosen.plans[0].feet_end.left.y() = chosen.plans[0].start.feet.right.y() + 0.01;  // crossing
  chosen.plans[0].swing.target = chosen.plans[0].feet_end.left;
  EXPECT_THAT(check_landings(test::planner_traits("mpc-herdt"), *herdt, chosen), ::testing::SizeIs(1u));
  // Its chosen landings checked as if it did not choose: each one off its command, and the region
  // its traits do not declare, once.
  const CheckFailures undeclared = check_landings(test::planner_traits("bcr"), *herdt, chosen);
  EXPECT_THAT(undeclared, ::testing::Contains(::testing::HasSubstr("commanded")));
  EXPECT_EQ(std::ranges::count_if(undeclared, [](const std::string& f) { return f.find("do not declare") != f.npos; }),
            1);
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

TEST_P(ConstrainedConformance, KeepsTheLipmZmpInTheSupportRegionBetweenSamplesToo) {
  const ZmpConstraintTrait& trait = *test::planner_traits(GetParam().planner).zmp_constraint;
  EXPECT_THAT(check_zmp_in_support(trait, run_, settings_.sole), IsEmpty());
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

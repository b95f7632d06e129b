// Every registered planner plans the forward walk and its stop through the same contract: solved,
// finite, exact LIPM motion from each reached state, the stop reached (for a planner that chooses
// its footsteps: at rest over its final stance), the ZMP in the support region (up to what a
// sampled constraint declares it may lose between samples).
#include <gtest/gtest.h>

#include <ostream>
#include <regex>

#include "core/planning/plan_sequence.hpp"
#include "experiments/registry/default_registries.hpp"
#include "tests/baselines/forward_walk.hpp"
#include "tests/support/lipm_integration.hpp"
#include "tests/support/registry_cases.hpp"
#include "tests/support/robot_settings.hpp"

namespace pedilab {
namespace {

struct WalkCase {
  std::string planner;
  double zmp_margin;  // how far the ZMP may cross the support region's edge [m] (dense check)
};

std::vector<WalkCase> walk_cases() {
  std::vector<WalkCase> out;
  for (const auto& e : default_registries().planners.entries()) {
    out.push_back({e.name, e.traits.zmp_constraint ? e.traits.zmp_constraint->between_samples : 0.0});
  }
  return out;
}

// For the test's name in CTest (without it, gtest prints the struct's bytes).
void PrintTo(const WalkCase& c, std::ostream* os) { *os << c.planner << ", ZMP within " << c.zmp_margin << " m"; }

class ForwardWalk : public ::testing::TestWithParam<WalkCase> {};

TEST_P(ForwardWalk, PlansTheWalkAndTheStop) {
  const WalkCase c = GetParam();
  const PlannerSettings& settings = test::robot_planner_settings();
  const auto planner = default_registries().planners.create(c.planner, settings);
  auto ws = planner->make_workspace();
  const auto commands = test::forward_walk();
  std::vector<IntervalPlan> plans;
  plan_sequence(*planner, *ws, test::standing_start(), commands, plans);
  ASSERT_EQ(plans.size(), commands.size());
  for (std::size_t k = 0; k < plans.size(); ++k) {
    const IntervalPlan& plan = plans[k];
    ASSERT_EQ(plan.diagnostics.status, SolveStatus::Solved) << c.planner << " interval " << k << ": " << plan.diagnostics.detail;
    EXPECT_TRUE(plan.diagnostics.zmp_entered_support) << k;
    for (std::size_t a = 0; a < 2; ++a) {
      const AxisPlan& axis = plan.axes[a];
      const auto reached = test::integrate_lipm(axis.trajectory, axis.problem.initial.position,
                                                axis.problem.initial.velocity, 400);
      EXPECT_NEAR(reached.position, axis.planned.com_end, 1e-8) << k;
      EXPECT_NEAR(reached.velocity, axis.planned.velocity_end, 1e-7) << k;
    }
    double worst = 0.0;
    for (int i = 0; i <= 1400; ++i) {
      const double t = plan.T * i / 1400.0;
      const PlanSample s = plan.sample(t);
      ASSERT_TRUE(s.com.allFinite() && s.zmp.allFinite());
      worst = std::min(worst, plan.support_region(t, settings.sole).signed_distance(s.zmp));
    }
    EXPECT_GE(worst, -c.zmp_margin) << c.planner << " interval " << k;
  }
  const PlannerState end = plans.back().end_state();
  if (test::planner_traits(c.planner).chooses_footsteps) {
    // Its own footsteps, and no COM target (a velocity reference): at rest over its final stance.
    const SupportRegion stance = double_support_region(end.feet, settings.sole);
    EXPECT_GT(stance.signed_distance(end.com.position.head<2>()), 0.02) << c.planner;
  } else {
    EXPECT_NEAR(end.com.position.x(), 0.20, 0.005) << c.planner;
    EXPECT_NEAR(end.com.position.y(), 0.0, 0.005) << c.planner;
  }
  EXPECT_LT(end.com.velocity.head<2>().norm(), 0.01) << c.planner;
}

INSTANTIATE_TEST_SUITE_P(Registry, ForwardWalk, ::testing::ValuesIn(walk_cases()),
                         [](const auto& param_info) { return test::test_name(param_info.param.planner); });

TEST(Registry, EveryEntryDeclaresWhatItIsAndWhatItFollows) {
  const Registries& r = default_registries();
  for (const auto& e : r.solvers.entries()) {
    SCOPED_TRACE(e.name);
    EXPECT_FALSE(e.description.empty());
    EXPECT_FALSE(e.traits.reference.empty());
    EXPECT_NE(r.planners.find(e.name), nullptr) << "no stepwise planner for the solver";
    EXPECT_EQ(e.traits.family == kCrossCheckFamily, e.traits.agreement_with_bcr.has_value());
  }
  for (const auto& e : r.planners.entries()) {
    SCOPED_TRACE(e.name);
    EXPECT_FALSE(e.description.empty());
    EXPECT_FALSE(e.traits.reference.empty());
    EXPECT_NE(e.traits.family, kExternalFamily) << "built-in planners name their family";
    EXPECT_TRUE(std::regex_match(e.traits.family, std::regex("[a-z]+(-[a-z]+)*"))) << e.traits.family;
    if (e.traits.zmp_constraint && !e.traits.zmp_constraint->margin_option.empty()) {
      EXPECT_NE(e.options.find(e.traits.zmp_constraint->margin_option), nullptr) << "margin option not an option";
    }
  }
}

TEST(Registry, EveryPlannerRefusesBadCommands) {
  for (const std::string& name : default_registries().planners.names()) {
    const auto planner = default_registries().planners.create(name, test::robot_planner_settings());
    auto ws = planner->make_workspace();
    std::vector<StepCommand> commands = test::forward_walk();
    commands[0].T = std::nan("");
    IntervalPlan plan;
    EXPECT_THROW(planner->plan({test::standing_start(), commands}, *ws, plan), InvalidCommand) << name;
  }
}

}  // namespace
}  // namespace pedilab

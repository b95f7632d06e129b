// Every baseline planner, and the paper's stepwise planner on every cross-check solver, plans the
// forward walk and its stop through the same contract: solved, finite, exact LIPM motion from
// each reached state, the stop reached, the ZMP in the support region.
#include <gtest/gtest.h>

#include <ostream>

#include "core/planning/plan_sequence.hpp"
#include "experiments/registry/default_registries.hpp"
#include "tests/baselines/forward_walk.hpp"
#include "tests/support/lipm_integration.hpp"
#include "tests/support/robot_settings.hpp"

namespace pedilab {
namespace {

struct WalkCase {
  const char* planner;
  double zmp_margin;  // how far the ZMP may cross the support region's edge [m] (dense check)
};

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
  EXPECT_NEAR(end.com.position.x(), 0.20, 0.005) << c.planner;
  EXPECT_NEAR(end.com.position.y(), 0.0, 0.005) << c.planner;
  EXPECT_LT(end.com.velocity.head<2>().norm(), 0.01) << c.planner;
}

INSTANTIATE_TEST_SUITE_P(Baselines, ForwardWalk,
                         ::testing::Values(WalkCase{"qp-ldlt", 0.0}, WalkCase{"ipopt", 0.0},
                                           WalkCase{"nlopt", 0.0}, WalkCase{"ceres", 0.0},
                                           WalkCase{"qp-box", 0.0}, WalkCase{"nlp-ipopt", 5e-4},
                                           WalkCase{"nlp-nlopt", 5e-4}, WalkCase{"nls-ceres", 0.004},
                                           WalkCase{"preview", 0.0}),
                         [](const auto& param_info) {
                           std::string name = param_info.param.planner;
                           std::erase(name, '-');
                           return name;
                         });

TEST(BaselineRegistry, EveryBaselineIsRegisteredByNameWithADescription) {
  const Registries& r = default_registries();
  for (const char* name : {"qp-ldlt", "ipopt", "nlopt", "ceres"}) {
    ASSERT_NE(r.solvers.find(name), nullptr) << name;
    EXPECT_FALSE(r.solvers.find(name)->description.empty());
    EXPECT_NE(r.planners.find(name), nullptr) << "no stepwise planner for " << name;
  }
  for (const char* name : {"qp-box", "nlp-ipopt", "nlp-nlopt", "nls-ceres", "preview"}) {
    ASSERT_NE(r.planners.find(name), nullptr) << name;
    EXPECT_FALSE(r.planners.find(name)->description.empty());
  }
}

TEST(BaselineRegistry, BaselinePlannersRefuseBadCommands) {
  for (const char* name : {"qp-box", "nlp-ipopt", "nlp-nlopt", "nls-ceres", "preview"}) {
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

// Every planner that declares an agreement with bcr (PlannerTraits::agreement_with_bcr) plans
// every shipped scenario as bcr does: each interval's boundary values within the declared relative
// tolerance (absolute below 1 m or 1 m/s), and the same lift-off.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "experiments/plan/plan_runner.hpp"
#include "tests/support/registry_cases.hpp"
#include "tests/support/robot_settings.hpp"
#include "tests/support/scenarios.hpp"

namespace pedilab {
namespace {

double difference(double a, double b) {
  const double d = std::abs(a - b);
  return std::abs(b) > 1.0 ? d / std::abs(b) : d;
}

PlanRun plan_with(const std::string& name, const Scenario& scenario) {
  const auto planner = default_registries().planners.create(name, test::robot_planner_settings());
  auto workspace = planner->make_workspace();
  return run_plan(name, *planner, *workspace, scenario);
}

class CrossCheckPlan : public ::testing::TestWithParam<std::string> {};

TEST_P(CrossCheckPlan, PlansEveryShippedScenarioAsBcrDoes) {
  const double tolerance = *test::planner_traits(GetParam()).agreement_with_bcr;
  for (const auto& file : test::shipped_scenarios()) {
    const Scenario scenario = load_scenario(file);
    SCOPED_TRACE(scenario.name);
    const PlanRun bcr = plan_with("bcr", scenario);
    const PlanRun other = plan_with(GetParam(), scenario);
    ASSERT_EQ(other.plans.size(), bcr.plans.size());
    double worst = 0.0;
    for (std::size_t k = 0; k < bcr.plans.size(); ++k) {
      for (std::size_t a = 0; a < 2; ++a) {
        const BoundaryValues& got = other.plans[k].axes[a].planned;
        const BoundaryValues& want = bcr.plans[k].axes[a].planned;
        for (const auto& [g, w] : {std::pair{got.zmp_start, want.zmp_start}, std::pair{got.zmp_end, want.zmp_end},
                                   std::pair{got.com_end, want.com_end}, std::pair{got.velocity_end, want.velocity_end}}) {
          worst = std::max(worst, difference(g, w));
        }
      }
      // Lift-off is the ZMP's first entry into the sole: agreeing trajectories agree on it to the
      // root finder's resolution.
      EXPECT_NEAR(other.plans[k].lift_off_time, bcr.plans[k].lift_off_time, 1e-6) << "interval " << k;
    }
    EXPECT_LE(worst, tolerance);
  }
}

INSTANTIATE_TEST_SUITE_P(Registry, CrossCheckPlan,
                         ::testing::ValuesIn(test::planners_where([](const PlannerTraits& traits) {
                           return traits.agreement_with_bcr.has_value();
                         })),
                         [](const auto& param_info) { return test::test_name(param_info.param); });

}  // namespace
}  // namespace pedilab

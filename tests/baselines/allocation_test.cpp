// Every planner and interval solver that declares itself allocation-free when warm
// (PlannerTraits::allocation_free_when_warm) is: a solve, or an interval re-planned with a warm
// workspace and plan, allocates nothing. Counted with a replaced operator new (not under
// AddressSanitizer, which owns the allocator). Ipopt, NLopt and Ceres allocate inside their
// solves (documented in their files) and do not declare it.
#include <gtest/gtest.h>

#include "core/planning/plan_sequence.hpp"
#include "experiments/registry/default_registries.hpp"
#include "tests/baselines/forward_walk.hpp"
#include "tests/support/allocation_counter.hpp"
#include "tests/support/random_problems.hpp"
#include "tests/support/registry_cases.hpp"
#include "tests/support/robot_settings.hpp"

namespace pedilab {
namespace {

class WarmSolve : public ::testing::TestWithParam<std::string> {};

TEST_P(WarmSolve, AllocatesNothing) {
  if (!test::allocations_counted()) GTEST_SKIP() << "allocator owned by the sanitizer";
  const auto solver = default_registries().solvers.create(GetParam(), SolverSettings{});
  auto workspace = solver->make_workspace();
  test::ProblemGenerator gen(1);
  std::vector<IntervalProblem> problems;
  for (int i = 0; i < 64; ++i) problems.push_back(gen.next());
  IntervalSolution solution;
  solver->solve(problems.front(), *workspace, solution);
  const long before = test::allocations();
  for (const auto& p : problems) solver->solve(p, *workspace, solution);
  EXPECT_EQ(test::allocations() - before, 0);
}

INSTANTIATE_TEST_SUITE_P(Registry, WarmSolve,
                         ::testing::ValuesIn(test::solvers_where([](const PlannerTraits& traits) {
                           return traits.allocation_free_when_warm;
                         })),
                         [](const auto& param_info) { return test::test_name(param_info.param); });

class WarmReplan : public ::testing::TestWithParam<std::string> {};

TEST_P(WarmReplan, AllocatesNothing) {
  // The whole forward walk and its stop, planned twice: the second time every interval finds its
  // workspace and its plan's storage sized.
  if (!test::allocations_counted()) GTEST_SKIP() << "allocator owned by the sanitizer";
  const auto planner = default_registries().planners.create(GetParam(), test::robot_planner_settings());
  auto workspace = planner->make_workspace();
  const auto commands = test::forward_walk();
  std::vector<IntervalPlan> plans;
  plan_sequence(*planner, *workspace, test::standing_start(), commands, plans);
  const long before = test::allocations();
  plan_sequence(*planner, *workspace, test::standing_start(), commands, plans);
  EXPECT_EQ(test::allocations() - before, 0);
  for (const IntervalPlan& plan : plans) EXPECT_EQ(plan.diagnostics.status, SolveStatus::Solved);
}

INSTANTIATE_TEST_SUITE_P(Registry, WarmReplan,
                         ::testing::ValuesIn(test::planners_where([](const PlannerTraits& traits) {
                           return traits.allocation_free_when_warm;
                         })),
                         [](const auto& param_info) { return test::test_name(param_info.param); });

}  // namespace
}  // namespace pedilab

// The hot paths that can avoid the heap do: qp-ldlt's solve, and a qp-box or preview interval
// re-planned with a warm workspace and plan. Counted with a replaced operator new (not under
// AddressSanitizer, which owns the allocator). Ipopt, NLopt and Ceres allocate inside their
// solves (documented in their files), so they are not counted.
#include <gtest/gtest.h>

#include "experiments/registry/default_registries.hpp"
#include "tests/baselines/forward_walk.hpp"
#include "tests/support/allocation_counter.hpp"
#include "tests/support/random_problems.hpp"
#include "tests/support/robot_settings.hpp"

namespace pedilab {
namespace {

TEST(BaselineAllocation, QpLdltSolveAllocatesNothing) {
  if (!test::allocations_counted()) GTEST_SKIP() << "allocator owned by the sanitizer";
  const auto solver = default_registries().solvers.create("qp-ldlt", SolverSettings{});
  auto workspace = solver->make_workspace();
  test::ProblemGenerator gen(1);
  std::vector<IntervalProblem> problems;
  for (int i = 0; i < 64; ++i) problems.push_back(gen.next());
  IntervalSolution solution;
  const long before = test::allocations();
  for (const auto& p : problems) solver->solve(p, *workspace, solution);
  EXPECT_EQ(test::allocations() - before, 0);
}

class WarmReplan : public ::testing::TestWithParam<const char*> {};

TEST_P(WarmReplan, AllocatesNothing) {
  if (!test::allocations_counted()) GTEST_SKIP() << "allocator owned by the sanitizer";
  const auto planner = default_registries().planners.create(GetParam(), test::robot_planner_settings());
  auto workspace = planner->make_workspace();
  const auto commands = test::forward_walk();
  const PlanRequest request{test::standing_start(), commands};
  IntervalPlan plan;
  planner->plan(request, *workspace, plan);  // sizes the workspace and the trajectories
  const long before = test::allocations();
  planner->plan(request, *workspace, plan);
  EXPECT_EQ(test::allocations() - before, 0);
  EXPECT_EQ(plan.diagnostics.status, SolveStatus::Solved);
}

INSTANTIATE_TEST_SUITE_P(Baselines, WarmReplan, ::testing::Values("qp-ldlt", "qp-box", "preview"),
                         [](const auto& param_info) {
                           std::string name = param_info.param;
                           std::erase(name, '-');
                           return name;
                         });

}  // namespace
}  // namespace pedilab

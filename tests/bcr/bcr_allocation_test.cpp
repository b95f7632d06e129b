// The bcr solve allocates nothing: proved with Eigen's runtime malloc guard and, outside
// AddressSanitizer builds (which own the allocator), with a count of every operator new.
#include <gtest/gtest.h>

#include <memory>
#include <vector>

#include <Eigen/Core>

#include "planners/bcr/bcr_solver.hpp"
#include "tests/support/allocation_counter.hpp"
#include "tests/support/random_problems.hpp"

namespace pedilab {
namespace {

TEST(BcrAllocation, SolveAllocatesNothing) {
  test::ProblemGenerator gen(1);
  std::vector<IntervalProblem> problems;
  for (int i = 0; i < 64; ++i) problems.push_back(gen.next(i % 8 == 0 ? 1.0 : gen.uniform(0.2, 3.0)));
  const BcrSolver solver;
  auto workspace = solver.make_workspace();
  IntervalSolution solution;
  const long before = test::allocations();
  Eigen::internal::set_is_malloc_allowed(false);  // any Eigen heap allocation now aborts
  for (const auto& p : problems) solver.solve(p, *workspace, solution);
  Eigen::internal::set_is_malloc_allowed(true);
  EXPECT_EQ(test::allocations() - before, 0);
}

// The counter the allocation tests rely on sees a heap allocation.
TEST(BcrAllocation, TheCounterSeesAnAllocation) {
  if (!test::allocations_counted()) GTEST_SKIP() << "allocator owned by the sanitizer";
  const long before = test::allocations();
  const auto buffer = std::make_unique<std::vector<double>>(16);
  EXPECT_EQ(buffer->size(), 16u);
  EXPECT_GE(test::allocations() - before, 2);  // the vector object and its elements
}

}  // namespace
}  // namespace pedilab

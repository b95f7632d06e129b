// The bcr solve allocates nothing: proved with Eigen's runtime malloc guard and, outside
// AddressSanitizer builds (which own the allocator), with a count of every operator new.
#include <gtest/gtest.h>

#include <atomic>
#include <cstdlib>
#include <new>

#include <Eigen/Core>

#include "planners/bcr/bcr_solver.hpp"
#include "tests/support/random_problems.hpp"

#if defined(__SANITIZE_ADDRESS__)
#define PEDILAB_COUNT_ALLOCATIONS 0
#else
#define PEDILAB_COUNT_ALLOCATIONS 1
#endif

namespace {
std::atomic<long> g_allocations{0};
}

#if PEDILAB_COUNT_ALLOCATIONS
// The replaced operator new pairs with these deletes; GCC cannot see that across the replacement.
#pragma GCC diagnostic ignored "-Wmismatched-new-delete"
void* operator new(std::size_t size) {
  g_allocations.fetch_add(1, std::memory_order_relaxed);
  if (void* p = std::malloc(size ? size : 1)) return p;
  throw std::bad_alloc();
}
void operator delete(void* p) noexcept { std::free(p); }
void operator delete(void* p, std::size_t) noexcept { std::free(p); }
#endif

namespace pedilab {
namespace {

TEST(BcrAllocation, SolveAllocatesNothing) {
  test::ProblemGenerator gen(1);
  std::vector<IntervalProblem> problems;
  for (int i = 0; i < 64; ++i) problems.push_back(gen.next(i % 8 == 0 ? 1.0 : gen.uniform(0.2, 3.0)));
  const BcrSolver solver;
  auto workspace = solver.make_workspace();
  IntervalSolution solution;
  const long before = g_allocations.load();
  Eigen::internal::set_is_malloc_allowed(false);  // any Eigen heap allocation now aborts
  for (const auto& p : problems) solver.solve(p, *workspace, solution);
  Eigen::internal::set_is_malloc_allowed(true);
  EXPECT_EQ(g_allocations.load() - before, 0);
}

}  // namespace
}  // namespace pedilab

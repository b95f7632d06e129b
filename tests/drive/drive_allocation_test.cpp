// The drive's per-step hot path (servo, physics, measurement, IK, recording; online also the
// bcr plan of each interval) allocates nothing: a second drive of the same motion, with its
// buffers sized by the first, counted with a replaced operator new (not under AddressSanitizer,
// which owns the allocator) and under Eigen's runtime malloc guard.
#include <gtest/gtest.h>

#include <atomic>
#include <cstdlib>
#include <new>

#include <Eigen/Core>

#include "core/driver/simulated_drive.hpp"
#include "tests/drive/drive_fixtures.hpp"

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

TEST(DriveAllocation, ASecondPlaybackAllocatesNothing) {
  const auto model = test::shipped_robot();
  const test::PlannedScenario walk = test::planned("walk-forward");
  SimulatedDrive sim(model);
  DriveSettings settings;
  settings.pushes.push_back({0.4, 0.1, {2.0, 0.0}});
  ASSERT_EQ(sim.drive.playback(walk.run.plans, settings).end, DriveEnd::Completed);
  const long before = g_allocations.load();
  Eigen::internal::set_is_malloc_allowed(false);  // any Eigen heap allocation now aborts
  const DriveResult& r = sim.drive.playback(walk.run.plans, settings);
  Eigen::internal::set_is_malloc_allowed(true);
  EXPECT_EQ(g_allocations.load() - before, 0);
  EXPECT_EQ(r.end, DriveEnd::Completed);
  EXPECT_GT(r.samples.size(), 3000u);
}

TEST(DriveAllocation, ASecondOnlineDriveWithBcrAllocatesNothing) {
  const auto model = test::shipped_robot();
  test::PlannedScenario walk = test::planned("walk-forward");
  SimulatedDrive sim(model);
  const DriveSettings settings;
  const auto run = [&] {
    return sim.drive.online(*walk.planner, *walk.workspace, walk.scenario.initial, walk.scenario.steps, settings).end;
  };
  ASSERT_EQ(run(), DriveEnd::Completed);
  const long before = g_allocations.load();
  Eigen::internal::set_is_malloc_allowed(false);
  const DriveEnd end = run();
  Eigen::internal::set_is_malloc_allowed(true);
  EXPECT_EQ(g_allocations.load() - before, 0);
  EXPECT_EQ(end, DriveEnd::Completed);
}

}  // namespace
}  // namespace pedilab

#pragma once
// The drive's allocation proof: a first online drive warms every buffer, a second must complete
// without one heap allocation (operator new counted, Eigen's malloc forbidden).
#include <gtest/gtest.h>

#include <Eigen/Core>

#include "core/driver/simulated_drive.hpp"
#include "tests/drive/drive_fixtures.hpp"
#include "tests/support/allocation_counter.hpp"

namespace pedilab::test {

inline void expect_second_online_drive_allocates_nothing(SimulatedDrive& sim, PlannedScenario& walk,
                                                         const DriveSettings& settings) {
  const auto run = [&] {
    return sim.drive.online(*walk.planner, *walk.workspace, walk.scenario.initial, walk.scenario.steps, settings).end;
  };
  ASSERT_EQ(run(), DriveEnd::Completed);
  const long before = allocations();
  Eigen::internal::set_is_malloc_allowed(false);
  const DriveEnd end = run();
  Eigen::internal::set_is_malloc_allowed(true);
  EXPECT_EQ(allocations() - before, 0);
  EXPECT_EQ(end, DriveEnd::Completed);
}

}  // namespace pedilab::test

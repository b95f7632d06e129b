// The shipped velocity-commanded walk (experiments/scenarios/velocity-walk.yaml: 0.1 m/s, then a
// stop) driven online on UT-mu2 comes to rest where its commands put it: the feet side by side
// 0.21 m ahead, the COM over their centre and still (the acceptance's "a velocity-command walk
// with a stop is driven to rest").
#include <gtest/gtest.h>

#include <iostream>

#include <fmt/format.h>

#include "core/driver/simulated_drive.hpp"
#include "tests/drive/drive_fixtures.hpp"

namespace pedilab {
namespace {

TEST(VelocityWalk, IsDrivenOnlineToRestOverItsLastStance) {
  test::PlannedScenario walk = test::planned("velocity-walk");
  ASSERT_TRUE(walk.run.unsolved().empty());
  SimulatedDrive sim(test::shipped_robot());
  const DriveResult& r =
      sim.drive.online(*walk.planner, *walk.workspace, walk.scenario.initial, walk.scenario.steps, DriveSettings{});
  ASSERT_EQ(r.end, DriveEnd::Completed) << (r.fall ? r.fall->detail : r.failure);
  const DriveSample& last = r.samples.back();
  std::cout << fmt::format("velocity walk online: COM at the end ({:.4f}, {:.4f}) m, speed {:.2e} m/s\n",
                           last.com.position.x(), last.com.position.y(), last.com.velocity.head<2>().norm());
  // Reached: (0.2099, 0.0000) m, 4e-4 m/s.
  EXPECT_NEAR(last.com.position.x(), 0.21, 0.005) << "over the stance the commands end at [m]";
  EXPECT_NEAR(last.com.position.y(), 0.0, 0.005) << "[m]";
  EXPECT_LT(last.com.velocity.head<2>().norm(), 0.005) << "at rest [m/s]";
  EXPECT_NEAR(last.left_sole.x(), 0.21, 0.005);
  EXPECT_NEAR(last.right_sole.x(), 0.21, 0.005);
}

}  // namespace
}  // namespace pedilab

// The shipped turn (experiments/scenarios/turn-walk.yaml: a 90 degree left turn in ten steps from a
// velocity command, then a stop) driven online on UT-mu2, open loop and with dcm-tracking: it
// completes without a fall, the trunk ends within 3 degrees of the commanded heading (the
// acceptance's bound), the feet stand turned where the plan put them and the robot comes to rest.
#include <gtest/gtest.h>

#include <cmath>
#include <iostream>

#include <fmt/format.h>

#include "core/driver/drive_metrics.hpp"
#include "core/driver/simulated_drive.hpp"
#include "core/driver/stabiliser_settings_for.hpp"
#include "experiments/registry/default_registries.hpp"
#include "tests/drive/drive_fixtures.hpp"

namespace pedilab {
namespace {

TEST(TurnWalk, IsDrivenOnlineToRestFacingTheCommandedHeading) {
  test::PlannedScenario turn = test::planned("turn-walk");
  ASSERT_TRUE(turn.run.unsolved().empty());
  const Feet& planned_end = turn.run.plans.back().feet_end;
  ASSERT_NEAR(planned_end.heading() * kDegreesPerRadian, 90.0, 1e-9) << "ten steps of 9 deg";
  SimulatedDrive sim(test::shipped_robot());
  const auto dcm = default_registries().stabilisers.create("dcm-tracking", stabiliser_settings_for(sim.robot));
  for (const Stabiliser* stabiliser : {static_cast<const Stabiliser*>(nullptr), dcm.get()}) {
    DriveSettings settings;
    settings.stabiliser = stabiliser;
    const DriveResult& r =
        sim.drive.online(*turn.planner, *turn.workspace, turn.scenario.initial, turn.scenario.steps, settings);
    const char* name = stabiliser ? "dcm-tracking" : "none";
    ASSERT_EQ(r.end, DriveEnd::Completed) << name << ": " << (r.fall ? r.fall->detail : r.failure);
    const DriveMetrics m = measure_drive(*test::shipped_robot(), r, sim.robot.contact_threshold());
    const DriveSample& last = r.samples.back();
    std::cout << fmt::format("turn-walk online, {}: trunk heading {:.2f} deg (planned {:.2f}), error max {:.2f} deg; "
                             "COM ({:.4f}, {:.4f}) m, speed {:.1e} m/s; feet {:.2f} / {:.2f} deg\n",
                             name, m.trunk_yaw_end * kDegreesPerRadian, m.planned_heading_end * kDegreesPerRadian,
                             m.heading_error_max * kDegreesPerRadian, last.com.position.x(), last.com.position.y(),
                             last.com.velocity.head<2>().norm(), last.left_sole_yaw * kDegreesPerRadian,
                             last.right_sole_yaw * kDegreesPerRadian);
    // Reached (development machine): none 89.67 deg, dcm-tracking 89.87 deg.
    EXPECT_LT(std::abs(m.heading_error_end) * kDegreesPerRadian, 3.0) << name;
    EXPECT_LT(std::abs(yaw_difference(last.left_sole_yaw, planned_end.left_yaw)) * kDegreesPerRadian, 3.0) << name;
    EXPECT_LT(std::abs(yaw_difference(last.right_sole_yaw, planned_end.right_yaw)) * kDegreesPerRadian, 3.0) << name;
    const Eigen::Vector2d centre = 0.5 * (planned_end.left + planned_end.right).head<2>();
    EXPECT_LT((last.com.position.head<2>() - centre).norm(), 0.01) << name << ": over the last stance [m]";
    EXPECT_LT(last.com.velocity.head<2>().norm(), 0.005) << name << ": at rest [m/s]";
  }
}

}  // namespace
}  // namespace pedilab

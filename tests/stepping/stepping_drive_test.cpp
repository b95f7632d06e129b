// Online drives with a stepping layer on the simulated UT-mu2: `none` is the drive without a layer
// to the bit; capture-point, unpushed, moves the steps by exactly the capture point's offset (the
// drive's own tracking error, millimetres) and walks the forward walk to its end, recording
// commanded and realised placements; a warm online drive with capture-point allocates nothing.
// There is no pushed test of capture-point surviving where none falls: over 140 pushes on
// walk-forward and walk-long it changed no outcome but one, for the worse (README "Stepping":
// the failures are IK stops at the boundary's start posture and falls before the moved step lands).
#include <gtest/gtest.h>

#include <cmath>

#include "core/driver/simulated_drive.hpp"
#include "core/driver/stabiliser_settings_for.hpp"
#include "core/robot/planner_settings.hpp"
#include "core/stepping/stepping_settings_for.hpp"
#include "experiments/registry/default_registries.hpp"
#include "tests/drive/allocation_check.hpp"
#include "tests/drive/drive_fixtures.hpp"

namespace pedilab {
namespace {

std::unique_ptr<const SteppingLayer> layer(const std::string& name) {
  // The shipped robot's planner settings with its leg reach (0.311 m).
  return default_registries().stepping.create(name, stepping_settings_for(planner_settings_for(*test::shipped_robot())));
}

const DriveResult& online(SimulatedDrive& sim, test::PlannedScenario& walk, const DriveSettings& settings) {
  return sim.drive.online(*walk.planner, *walk.workspace, walk.scenario.initial, walk.scenario.steps, settings);
}

TEST(SteppingDrive, NoneIsTheDriveWithoutALayerToTheBit) {
  test::PlannedScenario walk = test::planned("walk-forward");
  SimulatedDrive without(test::shipped_robot()), with_none(test::shipped_robot());
  const auto dcm_a = default_registries().stabilisers.create("dcm-tracking", stabiliser_settings_for(without.robot));
  const auto dcm_b = default_registries().stabilisers.create("dcm-tracking", stabiliser_settings_for(with_none.robot));
  const auto none = layer("none");
  DriveSettings settings;
  settings.pushes.push_back({1.0, 0.05, {0.0, 30.0}});
  settings.stabiliser = dcm_a.get();
  const DriveResult& a = online(without, walk, settings);
  settings.stabiliser = dcm_b.get();
  settings.stepping = none.get();
  test::PlannedScenario walk_b = test::planned("walk-forward");
  const DriveResult& b = online(with_none, walk_b, settings);
  EXPECT_FALSE(b.stepping_active);
  ASSERT_EQ(a.samples.size(), b.samples.size());
  for (std::size_t k = 0; k < a.samples.size(); ++k) {
    ASSERT_EQ(a.samples[k].com.position, b.samples[k].com.position) << k;
    ASSERT_EQ(a.torques.col(static_cast<Eigen::Index>(k)), b.torques.col(static_cast<Eigen::Index>(k))) << k;
  }
  for (const IntervalRecord& i : b.intervals) {
    EXPECT_FALSE(i.stepping_moved);
    EXPECT_EQ(i.commanded_target, i.realised_target);
  }
}

TEST(SteppingDrive, CapturePointUnpushedMovesTheStepsLittleAndWalksToTheEnd) {
  test::PlannedScenario walk = test::planned("walk-forward");
  SimulatedDrive sim(test::shipped_robot());
  const auto dcm = default_registries().stabilisers.create("dcm-tracking", stabiliser_settings_for(sim.robot));
  const auto cp = layer("capture-point");
  DriveSettings settings;
  settings.stabiliser = dcm.get();
  settings.stepping = cp.get();
  const DriveResult& r = online(sim, walk, settings);
  EXPECT_EQ(r.end, DriveEnd::Completed) << r.failure;
  EXPECT_TRUE(r.stepping_active);
  for (std::size_t k = 0; k < walk.scenario.steps.size(); ++k) {
    const IntervalRecord& i = r.intervals[k];
    EXPECT_EQ(i.commanded_target, walk.scenario.steps[k].target) << k;
    EXPECT_EQ(i.realised_target, r.plans[k].command.target) << k;
    if (walk.scenario.steps[k].foot == StepFoot::Stay) {
      EXPECT_EQ(i.realised_target, i.commanded_target) << "stay commands are not moved: " << k;
      continue;
    }
    // Unpushed, the capture point's offset is the drive's own tracking error: millimetres.
    EXPECT_LT(i.stepping.capture_point_offset.norm(), 0.02) << k;
    EXPECT_NEAR((i.realised_target - i.commanded_target).norm(), i.stepping.capture_point_offset.norm(), 1e-12) << k;
  }
}

// A planner that chooses its landings (mpc-herdt) records them as realised: its plan's, not the
// command's (its left landings sit at the inner edge of its rectangle: "mpc-herdt").
TEST(SteppingDrive, AFootstepChoosingPlannersLandingsAreRecordedAsRealised) {
  test::PlannedScenario walk = test::planned("walk-forward", "mpc-herdt");
  SimulatedDrive sim(test::shipped_robot());
  const auto dcm = default_registries().stabilisers.create("dcm-tracking", stabiliser_settings_for(sim.robot));
  DriveSettings settings;
  settings.stabiliser = dcm.get();
  const DriveResult& r = online(sim, walk, settings);
  EXPECT_EQ(r.end, DriveEnd::Completed) << r.failure;
  int chosen = 0;
  for (std::size_t k = 0; k < r.intervals.size(); ++k) {
    const IntervalRecord& i = r.intervals[k];
    const StepFoot foot = r.plans[k].command.foot;
    EXPECT_FALSE(i.stepping_moved);
    EXPECT_EQ(i.commanded_target, walk.scenario.steps[k].target) << k;
    if (foot == StepFoot::Stay) continue;
    EXPECT_EQ(i.realised_target, r.plans[k].feet_end.of(foot)) << k;
    chosen += (i.realised_target - i.commanded_target).head<2>().norm() > 1e-3 ? 1 : 0;
  }
  EXPECT_GE(chosen, 1) << "mpc-herdt landed every step on its command";
}

TEST(SteppingDrive, ASecondOnlineDriveWithCapturePointAllocatesNothing) {
  if (!test::allocations_counted()) GTEST_SKIP() << "allocations are not counted under AddressSanitizer";
  test::PlannedScenario walk = test::planned("walk-forward");
  SimulatedDrive sim(test::shipped_robot());
  const auto dcm = default_registries().stabilisers.create("dcm-tracking", stabiliser_settings_for(sim.robot));
  const auto cp = layer("capture-point");
  DriveSettings settings;
  settings.stabiliser = dcm.get();
  settings.stepping = cp.get();
  test::expect_second_online_drive_allocates_nothing(sim, walk, settings);
}

}  // namespace
}  // namespace pedilab

// Online drives with a stepping layer on the simulated UT-mu2: `none` is the drive without a layer
// to the bit; capture-point, unpushed, moves the steps by exactly the capture point's offset (the
// drive's own tracking error, millimetres) and walks the forward walk to its end, recording
// commanded and realised placements; with in_swing it moves the step in flight and the foot lands
// where the swing went; a warm online drive with capture-point allocates nothing.
// There is no pushed test of capture-point surviving where none falls: over 140 pushes on
// walk-forward and walk-long it changed no outcome but one, for the worse (docs/stepping.md "Stepping":
// the failures are IK stops at the boundary's start posture and falls before the moved step lands).
#include <gtest/gtest.h>

#include <cmath>

#include "core/driver/simulated_drive.hpp"
#include "core/driver/stabiliser_settings_for.hpp"
#include "core/robot/model_planner_settings.hpp"
#include "core/stepping/step_timing_stepping.hpp"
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

std::unique_ptr<const SteppingLayer> in_swing_capture_point() {
  return default_registries().stepping.create("capture-point",
                                              stepping_settings_for(planner_settings_for(*test::shipped_robot())),
                                              OptionValues({{"in_swing", 1.0}}));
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

// capture-point with in_swing moves the step in flight after a push: the swing goes where the
// layer put it at its last retarget, the step ends at its touchdown, and the foot lands there.
TEST(SteppingDrive, InSwingRetargetsTheStepInFlightAndTheFootLandsThere) {
  test::PlannedScenario walk = test::planned("walk-forward");
  SimulatedDrive sim(test::shipped_robot());
  const auto dcm = default_registries().stabilisers.create("dcm-tracking", stabiliser_settings_for(sim.robot));
  const auto cp = in_swing_capture_point();
  ASSERT_TRUE(cp->retargets_in_swing());
  DriveSettings settings;
  settings.stabiliser = dcm.get();
  settings.stepping = cp.get();
  // 2 N s forward as the left foot lifts: beyond what the stance sole's ZMP absorbs (1.5 N s
  // leaves the step within 3 mm of its command). The walk stops after the moved step has landed,
  // in the stop that follows (IK, docs/stepping.md "Stepping"): the test is of the move, not of recovery.
  settings.pushes.push_back({1.0, 0.1, {20.0, 0.0}});
  settings.replan_blend = 0.2;  // without, the IK stops 20 ms after the moved step lands
  const DriveResult& r = online(sim, walk, settings);
  ASSERT_GT(r.end_time, 2.0) << r.failure;
  const double dt = r.control_period;
  int retargeted = 0;
  for (std::size_t k = 0; k < r.intervals.size(); ++k) {
    const IntervalRecord& i = r.intervals[k];
    const IntervalPlan& plan = r.plans[k];
    if (!i.finished) break;
    if (plan.command.foot == StepFoot::Stay) {
      EXPECT_EQ(i.swing_retargets, 0) << k;
      continue;
    }
    // A step ends at its touchdown, never after the plan's T.
    EXPECT_LE(i.T, i.planned_T + 1e-12) << k;
    EXPECT_NEAR(i.planned_T, plan.T, 0.5 * dt) << k;
    // Every tick of the swing from the first to kSwingRetargetGuard before T asks the layer.
    EXPECT_LE(i.swing_retargets, static_cast<int>(std::lround((plan.T - kSwingRetargetGuard) / dt))) << k;
    EXPECT_EQ(plan.swing.target.head<2>(), plan.feet_end.of(plan.command.foot).head<2>()) << k;
    // Realised: the plan's landing, or where the swing was at an early touchdown.
    EXPECT_EQ(i.realised_target.head<2>(), plan.swing.position(i.T).head<2>()) << k;
    if (i.swing_retargets > 0) ++retargeted;
  }
  EXPECT_GE(retargeted, 1);
  // The interval the push hit (the third, a left step; the steps end at their touchdowns, so it
  // starts before 1.0 s): moved forward by the capture point's offset at its last retarget, which
  // the push made centimetres.
  const std::size_t pushed = 2;
  const IntervalRecord& i = r.intervals[pushed];
  ASSERT_LT(i.start_time, 1.0);
  ASSERT_GT(i.start_time + i.T, 1.1);
  EXPECT_GT(i.swing_retargets, 100);
  EXPECT_GT(i.realised_target.x() - i.commanded_target.x(), 0.01);
  EXPECT_TRUE(i.stepping_moved);
  // The foot landed near where the swing was at the touchdown (0.4 s later its sole centre): the
  // trunk pitched forward by the push carries the foot 24 mm past its reference, within 3 cm.
  const DriveSample& after = r.samples[static_cast<std::size_t>(std::lround((i.start_time + i.T + 0.4) / dt)) - 1];
  const Eigen::Vector3d& sole = r.plans[pushed].command.foot == StepFoot::Left ? after.left_sole : after.right_sole;
  EXPECT_LT((sole.head<2>() - i.realised_target.head<2>()).norm(), 0.03);
  EXPECT_GT(sole.x() - i.commanded_target.x(), 0.01);  // moved forward, as the layer asked
}

// step-timing with in_swing shortens the step in flight after a push: the swing lands at the
// touchdown the layer chose (sooner than T), the interval ends there, and the next starts from it.
TEST(SteppingDrive, StepTimingInFlightLandsTheStepSoonerAndTheIntervalEndsThere) {
  test::PlannedScenario walk = test::planned("walk-forward");
  SimulatedDrive sim(test::shipped_robot());
  const auto dcm = default_registries().stabilisers.create("dcm-tracking", stabiliser_settings_for(sim.robot));
  const auto timing = default_registries().stepping.create(
      "step-timing", stepping_settings_for(planner_settings_for(*test::shipped_robot())), OptionValues({{"in_swing", 1.0}}));
  ASSERT_TRUE(timing->retargets_in_swing());
  DriveSettings settings;
  settings.stabiliser = dcm.get();
  settings.stepping = timing.get();
  settings.pushes.push_back({1.0, 0.1, {20.0, 0.0}});  // 2 N s forward as the left foot lifts
  const DriveResult& r = online(sim, walk, settings);
  const double dt = r.control_period;
  int retimed = 0;
  for (std::size_t k = 0; k < r.intervals.size(); ++k) {
    const IntervalRecord& i = r.intervals[k];
    const IntervalPlan& plan = r.plans[k];
    if (!i.finished || !plan.swing.retimed) continue;
    ++retimed;
    EXPECT_LT(plan.swing.lands_at(), plan.T) << k;
    EXPECT_GE(plan.swing.lands_at(), StepTimingOptions{}.min_duration_share * plan.T - 1e-12) << k;
    // Ended at the touchdown (or a contact a little before it), the foot where the swing was.
    EXPECT_LE(i.T, plan.swing.lands_at() + 0.5 * dt) << k;
    EXPECT_GT(i.T, plan.lift_off_time) << k;
    EXPECT_EQ(i.realised_target.head<2>(), plan.swing.position(i.T).head<2>()) << k;
    if (k + 1 < r.intervals.size()) {
      EXPECT_NEAR(r.intervals[k + 1].start_time, i.start_time + i.T, 0.5 * dt) << k;
    }
  }
  EXPECT_GE(retimed, 1) << "the push moved no step's touchdown; ended: " << r.failure;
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

TEST(SteppingDrive, ASecondOnlineDriveRetargetingInTheSwingAllocatesNothing) {
  if (!test::allocations_counted()) GTEST_SKIP() << "allocations are not counted under AddressSanitizer";
  test::PlannedScenario walk = test::planned("walk-forward");
  SimulatedDrive sim(test::shipped_robot());
  const auto dcm = default_registries().stabilisers.create("dcm-tracking", stabiliser_settings_for(sim.robot));
  const auto cp = in_swing_capture_point();
  DriveSettings settings;
  settings.stabiliser = dcm.get();
  settings.stepping = cp.get();
  settings.pushes.push_back({1.1, 0.1, {10.0, 0.0}});
  test::expect_second_online_drive_allocates_nothing(sim, walk, settings);
}

}  // namespace
}  // namespace pedilab

// Bumpless replans (DriveSettings::replan_blend) on the simulated UT-mu2, bcr online with
// dcm-tracking and the kinematic estimator, on a floor tilted 1.6 deg about +x: each boundary plan
// starts at the estimated COM, which on the slope stands off the plan by the robot's lean, and at
// once (0) the IK's target steps by that much: the robot hops off both soles and its feet slide.
// Blended, it stays on its feet and walks on. Playback is unchanged; bad values are refused.
#include <gtest/gtest.h>

#include <cmath>
#include <iostream>
#include <numbers>

#include <fmt/format.h>

#include "core/driver/simulated_drive.hpp"
#include "core/driver/stabiliser_settings_for.hpp"
#include "experiments/registry/default_registries.hpp"
#include "tests/drive/drive_fixtures.hpp"

namespace pedilab {
namespace {

struct TiltedFloorDrive {
  test::PlannedScenario walk = test::planned("walk-forward");
  SimulatedDrive sim{test::shipped_robot()};
  std::unique_ptr<const Stabiliser> dcm =
      default_registries().stabilisers.create("dcm-tracking", stabiliser_settings_for(sim.robot));
  TiltedFloorDrive() {
    ModelPerturbation p;
    p.floor_tilt = 1.6 * std::numbers::pi / 180.0;
    p.floor_tilt_axis = 0.0;
    sim.robot.perturb(p);
  }
  DriveSettings settings(double blend) const {
    DriveSettings s;
    s.stabiliser = dcm.get();
    s.estimator.kind = ComEstimatorKind::Kinematic;
    s.replan_blend = blend;
    return s;
  }
  const DriveResult& online(double blend) {
    return sim.drive.online(*walk.planner, *walk.workspace, walk.scenario.initial, walk.scenario.steps,
                            settings(blend));
  }
};

// The motion's time with neither sole carrying anything, within 60 ms after each boundary [s].
double airborne_after_boundaries(const DriveResult& r) {
  int ticks = 0;
  for (const DriveSample& s : r.samples) {
    if (s.holding) continue;
    bool after_boundary = false;
    for (const IntervalRecord& interval : r.intervals) {
      after_boundary = after_boundary || (s.planned.t > interval.start_time && s.planned.t <= interval.start_time + 0.06);
    }
    if (after_boundary && s.left_force <= 0.0 && s.right_force <= 0.0) ++ticks;
  }
  return ticks * r.control_period;
}

TEST(ReplanBlend, KeepsTheRobotOnItsFeetAcrossTheReplansOnATiltedFloor) {
  TiltedFloorDrive at_once, blended;
  const DriveResult& a = at_once.online(0.0);
  const double a_airborne = airborne_after_boundaries(a);
  const DriveEnd a_end = a.end;
  const DriveResult& b = blended.online(0.2);
  const double b_airborne = airborne_after_boundaries(b);
  std::cout << fmt::format("1.6 deg floor, online: at once {} (off both soles {:.0f} ms after the boundaries), "
                           "blended 0.2 s {} ({:.0f} ms)\n",
                           to_string(a_end), 1e3 * a_airborne, to_string(b.end), 1e3 * b_airborne);
  // Measured: at once 132 ms off both soles within 60 ms of the boundaries, then an IK stop;
  // blended 8 ms (landings' bounces), and the walk completes.
  EXPECT_GT(a_airborne, 0.05) << "the stepped target lifts the robot off the floor";
  EXPECT_EQ(b.end, DriveEnd::Completed) << b.failure;
  EXPECT_LT(b_airborne, 0.02);
}

TEST(ReplanBlend, LeavesPlaybackAlone) {
  // Playback never replans: a blend changes nothing, to the bit.
  TiltedFloorDrive x, y;
  const DriveResult& a = x.sim.drive.playback(x.walk.run.plans, x.settings(0.0));
  const std::vector<DriveSample> first = a.samples;
  const DriveResult& b = y.sim.drive.playback(y.walk.run.plans, y.settings(0.5));
  ASSERT_EQ(first.size(), b.samples.size());
  for (std::size_t k = 0; k < first.size(); ++k) ASSERT_EQ(first[k].com.position, b.samples[k].com.position) << k;
}

TEST(ReplanBlend, RefusesATimeConstantOutOfRange) {
  TiltedFloorDrive d;
  for (double bad : {-0.1, kMaxReplanBlend + 0.1, std::nan("")}) {
    EXPECT_THROW(d.online(bad), std::invalid_argument) << bad;
  }
}

}  // namespace
}  // namespace pedilab

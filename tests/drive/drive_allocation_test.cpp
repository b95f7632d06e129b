// The drive's per-step hot path (servo, physics, measurement, IK, recording; online also the
// bcr plan of each interval) allocates nothing: a second drive of the same motion, with its
// buffers sized by the first, counted with a replaced operator new (not under AddressSanitizer,
// which owns the allocator) and under Eigen's runtime malloc guard (the sensors, the contact
// detector and the attitude filter run in every one). So does a perturbed online trial with
// reference latency, sensor latency, noise and bias, a tilted floor and a step, the kinematic
// estimator and COM noise, the perturbation's application included.
#include <gtest/gtest.h>

#include <Eigen/Core>

#include "core/driver/simulated_drive.hpp"
#include "tests/drive/allocation_check.hpp"
#include "tests/drive/drive_fixtures.hpp"
#include "tests/support/allocation_counter.hpp"

namespace pedilab {
namespace {

TEST(DriveAllocation, ASecondPlaybackAllocatesNothing) {
  const auto model = test::shipped_robot();
  const test::PlannedScenario walk = test::planned("walk-forward");
  SimulatedDrive sim(model);
  DriveSettings settings;
  settings.pushes.push_back({0.4, 0.1, {2.0, 0.0}});
  ASSERT_EQ(sim.drive.playback(walk.run.plans, settings).end, DriveEnd::Completed);
  const long before = test::allocations();
  Eigen::internal::set_is_malloc_allowed(false);  // any Eigen heap allocation now aborts
  const DriveResult& r = sim.drive.playback(walk.run.plans, settings);
  Eigen::internal::set_is_malloc_allowed(true);
  EXPECT_EQ(test::allocations() - before, 0);
  EXPECT_EQ(r.end, DriveEnd::Completed);
  EXPECT_GT(r.samples.size(), 3000u);
}

TEST(DriveAllocation, ASecondOnlineDriveWithBcrAllocatesNothing) {
  const auto model = test::shipped_robot();
  test::PlannedScenario walk = test::planned("walk-forward");
  SimulatedDrive sim(model);
  const DriveSettings settings;
  test::expect_second_online_drive_allocates_nothing(sim, walk, settings);
}

TEST(DriveAllocation, APerturbedOnlineTrialAllocatesNothingPerturbationIncluded) {
  const auto model = test::shipped_robot();
  test::PlannedScenario walk = test::planned("walk-forward");
  SimulatedDrive sim(model);
  ModelPerturbation perturbation;
  perturbation.mass_scale.assign(static_cast<std::size_t>(perturbed_link_count(*model)), 1.05);
  perturbation.trunk_com_offset = {0.003, -0.002};
  perturbation.friction = 0.7;
  perturbation.servo_gain_scale = 0.9;
  perturbation.latency = 0.0015;
  // The sensors and the floor (the readout, its latency history and noise; the tilted floor and
  // the step) per tick and in perturb() alike.
  perturbation.sensors.latency = 0.0025;
  perturbation.sensors.force_sd = 0.5;
  perturbation.sensors.torque_sd = 0.01;
  perturbation.sensors.gyro_sd = 0.002;
  perturbation.sensors.accelerometer_sd = 0.02;
  perturbation.sensors.gyro_bias = {0.001, -0.002, 0.003};
  perturbation.sensors.noise_seed = 9;
  perturbation.floor_tilt = 0.003;
  perturbation.floor_tilt_axis = 1.0;
  perturbation.floor_step = FloorStep{{0.5, 0.5}, {0.6, 0.6}, 0.003};  // out of the walk's way
  DriveSettings settings;
  settings.estimator.kind = ComEstimatorKind::Kinematic;
  settings.com_noise = {0.001, 3};
  settings.pushes.push_back({1.2, 0.1, {0.0, 5.0}});
  const auto trial = [&] {
    sim.robot.perturb(perturbation);
    return sim.drive.online(*walk.planner, *walk.workspace, walk.scenario.initial, walk.scenario.steps, settings).end;
  };
  ASSERT_EQ(trial(), DriveEnd::Completed);
  const long before = test::allocations();
  Eigen::internal::set_is_malloc_allowed(false);
  const DriveEnd end = trial();
  Eigen::internal::set_is_malloc_allowed(true);
  EXPECT_EQ(test::allocations() - before, 0);
  EXPECT_EQ(end, DriveEnd::Completed);
}

}  // namespace
}  // namespace pedilab

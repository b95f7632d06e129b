// The kinematic COM estimator (joint encoders and IMU only) against the simulation's COM on a
// standing robot, nudged, and on the walking robot (the paper's forward walk with bcr, each
// sample and each interval boundary); online replanning fed by it; the COM noise given to the
// planner (seeded, deterministic, of the stated size) and the Gaussian numbers behind it.
#include <gtest/gtest.h>

#include <cmath>
#include <iostream>

#include <fmt/format.h>

#include "core/driver/kinematic_com_estimator.hpp"
#include "core/driver/simulated_drive.hpp"
#include "tests/drive/drive_fixtures.hpp"

namespace pedilab {
namespace {

// Position errors in 3-D; velocity errors horizontal, what a LIPM planner starts from.
struct Errors {
  double position_max = 0.0, velocity_max = 0.0, velocity_sum2 = 0.0;
  int n = 0;
  void add(const ComState& estimate, const ComState& truth) {
    position_max = std::max(position_max, (estimate.position - truth.position).norm());
    const double v = (estimate.velocity - truth.velocity).head<2>().norm();
    velocity_max = std::max(velocity_max, v);
    velocity_sum2 += v * v;
    ++n;
  }
  double velocity_rms() const { return n > 0 ? std::sqrt(velocity_sum2 / n) : 0.0; }
  std::string show() const {
    return fmt::format("position max {:.3f} mm; velocity max {:.1f} mm/s, RMS {:.1f} mm/s", 1e3 * position_max,
                       1e3 * velocity_max, 1e3 * velocity_rms());
  }
};

TEST(KinematicComEstimator, MatchesTheSimulatorsComOnAStandingRobotNudged) {
  const auto model = test::shipped_robot();
  MujocoRobot robot(model);
  robot.reset(test::nominal_on_floor(model));
  KinematicComEstimator estimator(model, robot.control_period());
  // It stands where the simulation put it (a drive gives the plan's initial foot position).
  estimator.start(robot.measurement(), StepFoot::Left, robot.measurement().left.sole_centre, 20.0);
  Errors still, nudged;
  double speed_max = 0.0;
  for (int k = 1; k <= 2000; ++k) {
    // A 5 N push forward and sideways between 1.0 and 1.2 s: the COM moves, the feet stay (twice
    // that rolls the soles by millimetres).
    robot.set_external_force(k > 1000 && k <= 1200 ? Eigen::Vector3d(4.0, -3.0, 0.0) : Eigen::Vector3d::Zero());
    robot.step();
    estimator.update(robot.measurement());
    if (k > 100) (k <= 1000 ? still : nudged).add(estimator.estimate().com, robot.measurement().com);
    speed_max = std::max(speed_max, robot.measurement().com.velocity.norm());
  }
  std::cout << "standing: " << still.show() << "\nnudged (COM speed up to " << 1e3 * speed_max
            << " mm/s): " << nudged.show() << "\n";
  EXPECT_GT(speed_max, 0.005) << "the nudge moved the COM";
  // Stated tolerances. Standing: 0.1 mm, 3 mm/s (the servos' and the soft contacts' ripple in the
  // simulator's COM velocity, which the low-pass does not follow). Nudged: 0.5 mm (the soles roll
  // a little: not flat on the floor), 8 mm/s (the low-pass lags the push's onset by 8 ms).
  EXPECT_LT(still.position_max, 1e-4);
  EXPECT_LT(still.velocity_max, 3e-3);
  EXPECT_LT(nudged.position_max, 5e-4);
  EXPECT_LT(nudged.velocity_max, 8e-3);
  // The other sole is where the simulation has it.
  EXPECT_LT((estimator.estimate().soles.right - robot.measurement().right.sole_centre).norm(), 5e-4);
}

TEST(KinematicComEstimator, MatchesTheSimulatorsComOnTheWalkingRobot) {
  const auto model = test::shipped_robot();
  const test::PlannedScenario walk = test::planned("walk-forward");
  SimulatedDrive sim(model);
  DriveSettings settings;
  settings.estimator.kind = ComEstimatorKind::Kinematic;
  const DriveResult& r = sim.drive.playback(walk.run.plans, settings);
  ASSERT_EQ(r.end, DriveEnd::Completed);
  EXPECT_EQ(r.estimator, ComEstimatorKind::Kinematic);
  Errors samples, boundaries;
  for (const DriveSample& s : r.samples) samples.add(s.estimated_com, s.com);
  for (const IntervalRecord& i : r.intervals) boundaries.add(i.estimated_start, i.measured_start);
  std::cout << "walk-forward, every sample: " << samples.show() << "\n  at the interval boundaries: "
            << boundaries.show() << "\n";
  // Stated tolerances (reached with the IMU's attitude: 4.7 mm; 7.0 mm/s RMS, 26 mm/s at a landing;
  // 22 mm/s at the boundaries; with the simulator's true orientation, before the IMU, 4.6 mm,
  // 5.2 mm/s, 37 mm/s and 16 mm/s). Position: the leg odometry carries the stance soles' slip and
  // roll over the walk.
  // Velocity: the simulator's COM velocity jumps at each landing and rings with the soft contact,
  // which the low-pass neither follows nor should.
  EXPECT_LT(samples.position_max, 0.006);
  EXPECT_LT(samples.velocity_rms(), 0.008);
  EXPECT_LT(samples.velocity_max, 0.05);
  EXPECT_LT(boundaries.position_max, 0.006);
  EXPECT_LT(boundaries.velocity_max, 0.025);
}

TEST(KinematicComEstimator, FeedsOnlineReplanningOnTheForwardWalk) {
  const auto model = test::shipped_robot();
  test::PlannedScenario walk = test::planned("walk-forward");
  SimulatedDrive sim(model);
  DriveSettings settings;
  settings.estimator.kind = ComEstimatorKind::Kinematic;
  const DriveResult& r =
      sim.drive.online(*walk.planner, *walk.workspace, walk.scenario.initial, walk.scenario.steps, settings);
  ASSERT_EQ(r.end, DriveEnd::Completed) << (r.fall ? r.fall->detail : r.failure);
  for (std::size_t k = 0; k < r.intervals.size(); ++k) {
    const IntervalRecord& i = r.intervals[k];
    EXPECT_EQ(i.planned_start.position, i.estimated_start.position) << "bcr starts from what it is given: " << k;
    EXPECT_EQ(i.planned_start.velocity, i.estimated_start.velocity) << k;
    EXPECT_NE(i.estimated_start.position, i.measured_start.position) << "not the simulator's truth: " << k;
  }
}

TEST(ComNoise, OnlineThePlannerGetsTheEstimatePlusSeededNoiseOfTheStatedSize) {
  const auto model = test::shipped_robot();
  test::PlannedScenario walk = test::planned("walk-forward");
  SimulatedDrive sim(model);
  const auto boundary_noise = [&](std::uint64_t seed) {
    DriveSettings settings;
    settings.com_noise = {0.001, seed};
    const DriveResult& r =
        sim.drive.online(*walk.planner, *walk.workspace, walk.scenario.initial, walk.scenario.steps, settings);
    EXPECT_EQ(r.end, DriveEnd::Completed);
    std::vector<Eigen::Vector3d> noise;
    for (const IntervalRecord& i : r.intervals) {
      noise.push_back(i.estimated_start.position - i.measured_start.position);  // the simulator's truth + noise
      EXPECT_EQ(i.planned_start.position, i.estimated_start.position);
      EXPECT_EQ(i.estimated_start.velocity, i.measured_start.velocity) << "the velocity is left alone";
    }
    return noise;
  };
  const std::vector<Eigen::Vector3d> a = boundary_noise(7), b = boundary_noise(7), c = boundary_noise(8);
  ASSERT_EQ(a.size(), 7u);
  double sum2 = 0.0;
  for (std::size_t k = 0; k < a.size(); ++k) {
    EXPECT_EQ(a[k], b[k]) << "one seed, one noise: " << k;
    EXPECT_NE(a[k], c[k]) << k;
    sum2 += a[k].squaredNorm();
  }
  const double sd = std::sqrt(sum2 / (3.0 * static_cast<double>(a.size())));
  EXPECT_GT(sd, 0.0005);  // 21 draws of sd 1 mm: within a factor 2 with probability > 0.999
  EXPECT_LT(sd, 0.002);
  // Playback gives the planner nothing: no noise.
  DriveSettings settings;
  settings.com_noise = {0.001, 7};
  for (const IntervalRecord& i : sim.drive.playback(walk.run.plans, settings).intervals) {
    EXPECT_EQ(i.estimated_start.position, i.measured_start.position);
  }
}

TEST(GaussianNoise, IsStandardNormalAndTheSameSequenceEverywhere) {
  GaussianNoise noise(42);
  double sum = 0.0, sum2 = 0.0, sum4 = 0.0;
  const int n = 200000;
  for (int i = 0; i < n; ++i) {
    const double x = noise.next();
    ASSERT_TRUE(std::isfinite(x));
    sum += x;
    sum2 += x * x;
    sum4 += x * x * x * x;
  }
  EXPECT_NEAR(sum / n, 0.0, 0.01);    // 4.5 standard errors
  EXPECT_NEAR(sum2 / n, 1.0, 0.015);  // 4.7 standard errors
  EXPECT_NEAR(sum4 / n, 3.0, 0.12);   // the normal's kurtosis
  // mt19937_64's sequence is the standard's, Box-Muller is ours: fixed values for a fixed seed
  // (to the last bits of the platform's log, sqrt, cos and sin).
  GaussianNoise a(7);
  EXPECT_NEAR(a.next(), 0.7130298338875809, 1e-15);
  EXPECT_NEAR(a.next(), -0.23514359878547864, 1e-15);
  EXPECT_NEAR(a.next(), 1.6105563141402484, 1e-15);
  noise.seed(7);
  a.seed(7);
  EXPECT_EQ(noise.next(), a.next()) << "seed() restarts the sequence";
}

}  // namespace
}  // namespace pedilab

// The trunk attitude from the IMU (AttitudeEstimator): a constant rotation integrated exactly, a
// tilt pulled in from the accelerometer at the stated rates, the gyro's bias calibrated standing;
// on the walking robot its error and what it does to the kinematic COM estimator against the
// simulator's true orientation, and the estimated DCM.
#include <gtest/gtest.h>

#include <cmath>
#include <iostream>
#include <numbers>

#include <fmt/format.h>

#include "core/driver/attitude_estimator.hpp"
#include "core/driver/drive_metrics.hpp"
#include "core/driver/simulated_drive.hpp"
#include "tests/drive/drive_fixtures.hpp"

namespace pedilab {
namespace {

constexpr double kDt = 0.001, kG = 9.81;

// What an ideal IMU on a body at rest orientation `q`, turning at `rate` (body frame), reads.
ImuMeasurement imu_reading(const Eigen::Quaterniond& q, const Eigen::Vector3d& rate) {
  return {rate, q.conjugate() * Eigen::Vector3d(0.0, 0.0, kG)};
}

TEST(AttitudeEstimator, IntegratesAConstantRateExactlyAndHoldsWithoutRotation) {
  AttitudeEstimator e;
  AttitudeFilterSettings s;
  s.estimate_gyro_bias = false;
  e.start(Eigen::Quaterniond::Identity(), kDt, kG, s);
  const Eigen::Vector3d rate(0.0, 0.0, 0.5);  // yaw: the accelerometer has nothing to say about it
  Eigen::Quaterniond truth = Eigen::Quaterniond::Identity();
  for (int k = 0; k < 1000; ++k) {
    e.update(imu_reading(truth, rate));
    truth = truth * Eigen::Quaterniond(Eigen::AngleAxisd(0.5 * kDt, Eigen::Vector3d::UnitZ()));
  }
  EXPECT_LT(e.orientation().angularDistance(truth), 1e-12);
}

TEST(AttitudeEstimator, PullsATiltErrorInAtTheStandingCutoff) {
  // Started 2 deg off in roll, the robot level and still: the error decays as exp(-2 pi fc t).
  AttitudeFilterSettings s;
  s.estimate_gyro_bias = false;
  AttitudeEstimator e;
  const double start = 2.0 * std::numbers::pi / 180.0;
  e.start(Eigen::Quaterniond(Eigen::AngleAxisd(start, Eigen::Vector3d::UnitX())), kDt, kG, s);
  e.set_standing(true);
  for (int k = 0; k < 100; ++k) e.update(imu_reading(Eigen::Quaterniond::Identity(), Eigen::Vector3d::Zero()));
  const double expected = start * std::exp(-2.0 * std::numbers::pi * s.standing_cutoff * 0.1);
  EXPECT_NEAR(e.orientation().angularDistance(Eigen::Quaterniond::Identity()), expected, 0.03 * expected);
  // Walking, at 0.02 Hz: over 0.1 s it barely moves.
  e.set_standing(false);
  const double before = e.orientation().angularDistance(Eigen::Quaterniond::Identity());
  for (int k = 0; k < 100; ++k) e.update(imu_reading(Eigen::Quaterniond::Identity(), Eigen::Vector3d::Zero()));
  EXPECT_NEAR(e.orientation().angularDistance(Eigen::Quaterniond::Identity()),
              before * std::exp(-2.0 * std::numbers::pi * s.cutoff * 0.1), 0.01 * before);
}

TEST(AttitudeEstimator, CalibratesTheGyroBiasWithinTheSettlingTime) {
  // Standing still 0.5 s (a drive's settling) with a biased gyro, then "walking" 5 s at rest.
  const Eigen::Vector3d bias(0.01, -0.008, 0.005);  // rad/s, about 0.5 deg/s
  AttitudeEstimator e;
  AttitudeFilterSettings s;
  s.standing_tilt_bias = true;  // the default takes the vertical axis' alone
  e.start(Eigen::Quaterniond::Identity(), kDt, kG, s);
  e.set_standing(true);
  for (int k = 0; k < 500; ++k) e.update(imu_reading(Eigen::Quaterniond::Identity(), bias));
  e.set_standing(false);
  std::cout << fmt::format("after 0.5 s standing: tilt {:.4f} deg, bias error ({:.2e}, {:.2e}, {:.2e}) rad/s\n",
                           e.orientation().angularDistance(Eigen::Quaterniond::Identity()) * 180.0 / std::numbers::pi,
                           e.gyro_bias().x() - bias.x(), e.gyro_bias().y() - bias.y(), e.gyro_bias().z() - bias.z());
  // The tilt axes' bias loop (critically damped, 2 / kp = 0.11 s) within 10 % after 0.5 s; the
  // vertical one, the gyro's mean, to the slight tilt of "vertical".
  EXPECT_LT((e.gyro_bias() - bias).head<2>().norm(), 0.1 * bias.head<2>().norm());
  EXPECT_NEAR(e.gyro_bias().z(), bias.z(), 1e-4);
  for (int k = 0; k < 5000; ++k) e.update(imu_reading(Eigen::Quaterniond::Identity(), bias));
  // Uncalibrated, 5.5 s of this bias would have turned it by 3.6 deg.
  EXPECT_LT(e.orientation().angularDistance(Eigen::Quaterniond::Identity()), 0.2 * std::numbers::pi / 180.0);

  // By default only the vertical axis' bias is taken standing (exactly the gyro's mean along it).
  AttitudeEstimator d;
  d.start(Eigen::Quaterniond::Identity(), kDt, kG, AttitudeFilterSettings{});
  d.set_standing(true);
  for (int k = 0; k < 500; ++k) d.update(imu_reading(Eigen::Quaterniond::Identity(), bias));
  d.set_standing(false);
  EXPECT_NEAR(d.gyro_bias().z(), bias.z(), 1e-4);
  EXPECT_LT(d.gyro_bias().head<2>().norm(), 1e-12);
}

TEST(AttitudeEstimator, RefusesBadSettings) {
  AttitudeEstimator e;
  AttitudeFilterSettings s;
  s.cutoff = 0.0;
  EXPECT_THROW(e.start(Eigen::Quaterniond::Identity(), kDt, kG, s), std::invalid_argument);
  s = {};
  s.gate = -1.0;
  EXPECT_THROW(e.start(Eigen::Quaterniond::Identity(), kDt, kG, s), std::invalid_argument);
}

SensingMetrics sensing_of_walk(const std::string& scenario, const ModelPerturbation& p = {}) {
  const auto model = test::shipped_robot();
  const test::PlannedScenario walk = test::planned(scenario);
  SimulatedDrive sim(model);
  sim.robot.perturb(p);
  DriveSettings settings;
  settings.estimator.kind = ComEstimatorKind::Kinematic;
  const DriveResult& r = sim.drive.playback(walk.run.plans, settings);
  EXPECT_EQ(r.end, DriveEnd::Completed);
  const SensingMetrics m = measure_drive(*model, r, sim.robot.contact_threshold()).sensing;
  std::cout << fmt::format("{}: attitude error max {:.3f} deg (RMS {:.3f}); COM error max {:.2f} mm (RMS {:.2f}); DCM "
                           "error max {:.2f} mm (RMS {:.2f}), lag {:.0f} ms\n",
                           scenario, m.attitude_error_max * 180.0 / std::numbers::pi,
                           m.attitude_error_rms * 180.0 / std::numbers::pi, 1e3 * m.com_error_max, 1e3 * m.com_error_rms,
                           1e3 * m.dcm_error_max, 1e3 * m.dcm_error_rms, 1e3 * m.dcm_lag);
  return m;
}

constexpr double kDegree = std::numbers::pi / 180.0;

// The kinematic estimator on the IMU's attitude. With the simulator's true orientation (before
// the IMU, measured on the same walks) its COM error was 4.50 mm max (RMS 2.59) on walk-forward and
// 12.5 mm (6.4) on walk-long: the IMU adds a few tenths of a millimetre; the leg odometry (the
// stance soles' roll and slip) stays the larger part.
TEST(AttitudeEstimator, OnTheWalkingRobotStaysWithinAFewTenthsOfADegree) {
  const SensingMetrics forward = sensing_of_walk("walk-forward");
  // Stated bounds. Reached: 0.18 deg; 4.7 mm (RMS 2.7); DCM 7.2 mm (RMS 3.2).
  EXPECT_LT(forward.attitude_error_max, 0.5 * kDegree);
  EXPECT_LT(forward.com_error_max, 0.0055);
  EXPECT_LT(forward.com_error_rms, 0.0035);
  EXPECT_LT(forward.dcm_error_rms, 0.005);
  EXPECT_LE(forward.dcm_lag, 0.01) << "the velocity's 20 Hz low-pass: 8 ms at most";
  const SensingMetrics long_walk = sensing_of_walk("walk-long");
  // Reached: 0.24 deg over its 10 s; 12.2 mm (12.5 with the true orientation).
  EXPECT_LT(long_walk.attitude_error_max, 0.5 * kDegree);
  EXPECT_LT(long_walk.com_error_max, 0.015);
}

TEST(AttitudeEstimator, WithAGyroAndAccelerometerOfRealisticNoiseAndBias) {
  ModelPerturbation p;
  p.sensors.gyro_sd = 0.002;  // rad/s per sample: ~0.005 deg/s/sqrt(Hz) at 1 kHz
  p.sensors.accelerometer_sd = 0.02;
  p.sensors.noise_seed = 5;
  const SensingMetrics noisy = sensing_of_walk("walk-forward", p);
  // Noise alone: reached 0.18 deg, COM 4.6 mm.
  EXPECT_LT(noisy.attitude_error_max, 0.5 * kDegree);
  EXPECT_LT(noisy.com_error_max, 0.0055);
  p.sensors.gyro_bias = {0.0087, -0.0087, 0.005};  // 0.5 deg/s
  p.sensors.accelerometer_bias = {0.05, -0.05, 0.05};
  const SensingMetrics biased = sensing_of_walk("walk-forward", p);
  // The tilt axes' bias is pulled in only while walking, slowly: reached 1.6 deg, COM 8.4 mm (the
  // accelerometer's bias alone tilts its "up" by 0.4 deg, which no filter can see).
  EXPECT_LT(biased.attitude_error_max, 2.0 * kDegree);
  EXPECT_LT(biased.com_error_max, 0.010);
}

}  // namespace
}  // namespace pedilab

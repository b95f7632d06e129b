// The trunk attitude from the IMU (AttitudeEstimator): a constant rotation integrated exactly, a
// tilt pulled in from the accelerometer at the stated rates, the gyro's bias calibrated standing;
// on the walking robot its error and what it does to the kinematic COM estimator against the
// simulator's true orientation, and the estimated DCM.
#include <gtest/gtest.h>

#include <algorithm>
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

// A rigid body rocking about a support point below its IMU, as UT-mu2 rocks on a floor tilted under
// soles set down level (1.6 deg, +-1.5 deg at 3.6 Hz, the IMU 0.3 m above the pivot): what the IMU
// reads, gyro and specific force in the body frame.
ImuMeasurement rocking_reading(double t, const Eigen::Vector3d& lever_arm) {
  constexpr double kMean = 1.6 * std::numbers::pi / 180.0, kAmplitude = 1.5 * std::numbers::pi / 180.0;
  constexpr double kFrequency = 2.0 * std::numbers::pi * 3.6;
  const double roll = kMean + kAmplitude * std::sin(kFrequency * t);
  const Eigen::Vector3d rate(kAmplitude * kFrequency * std::cos(kFrequency * t), 0.0, 0.0);
  const Eigen::Vector3d acceleration(-kAmplitude * kFrequency * kFrequency * std::sin(kFrequency * t), 0.0, 0.0);
  const Eigen::Quaterniond q(Eigen::AngleAxisd(roll, Eigen::Vector3d::UnitX()));
  return {rate, q.conjugate() * Eigen::Vector3d(0.0, 0.0, kG) + acceleration.cross(lever_arm) +
                    rate.cross(rate.cross(lever_arm))};
}

double rocking_roll(double t) {
  return (1.6 + 1.5 * std::sin(2.0 * std::numbers::pi * 3.6 * t)) * std::numbers::pi / 180.0;
}

TEST(AttitudeEstimator, TakesTheRockingAboutTheSupportOutOfTheAccelerometer) {
  // Settling 0.5 s from an upright start. The pivot is the sole's edge, 35 mm beside the sole
  // centre the estimator takes for it.
  const Eigen::Vector3d pivot_to_imu(0.0, 0.035, 0.3), centre_to_imu(0.0, 0.0, 0.3);
  const auto settle = [&](const Eigen::Vector3d& lever_arm) {
    AttitudeFilterSettings s;
    s.estimate_gyro_bias = false;
    AttitudeEstimator e;
    e.start(Eigen::Quaterniond::Identity(), kDt, kG, s);
    e.set_standing(true);
    double worst = 0.0;
    for (int k = 0; k < 500; ++k) {
      e.update(rocking_reading(k * kDt, pivot_to_imu), lever_arm);
      const Eigen::Quaterniond truth(Eigen::AngleAxisd(rocking_roll(k * kDt), Eigen::Vector3d::UnitX()));
      if (k >= 300) worst = std::max(worst, e.orientation().angularDistance(truth));  // after 5 time constants
    }
    return worst * 180.0 / std::numbers::pi;
  };
  const double uncompensated = settle(Eigen::Vector3d::Zero()), compensated = settle(centre_to_imu);
  std::cout << fmt::format("rocking settle, tilt error max over its last 0.2 s: {:.2f} deg uncompensated, "
                           "{:.3f} deg with the lever arm\n",
                           uncompensated, compensated);
  EXPECT_GT(uncompensated, 5.0);   // the rocking's 2.5 m/s^2 at the IMU taken for gravity
  EXPECT_LT(compensated, 0.3);     // the pivot's 35 mm offset and the half-period lag
  // Without rocking the lever arm changes nothing: a body at rest reads gravity alone.
  AttitudeFilterSettings exact;
  exact.estimate_gyro_bias = false;  // else the bias estimate is a rotation the lever arm acts on
  AttitudeEstimator a, b;
  a.start(Eigen::Quaterniond::Identity(), kDt, kG, exact);
  b.start(Eigen::Quaterniond::Identity(), kDt, kG, exact);
  a.set_standing(true);
  b.set_standing(true);
  const Eigen::Quaterniond tilted(Eigen::AngleAxisd(0.02, Eigen::Vector3d::UnitY()));
  for (int k = 0; k < 200; ++k) {
    a.update(imu_reading(tilted, Eigen::Vector3d::Zero()));
    b.update(imu_reading(tilted, Eigen::Vector3d::Zero()), centre_to_imu);
  }
  EXPECT_LT(a.orientation().angularDistance(b.orientation()), 1e-15);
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
  // Stated bounds. Reached: 0.20 deg; 4.7 mm (RMS 2.7); DCM 7.2 mm (RMS 3.2).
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
  // Noise alone: reached 0.45 deg (0.18 before the settling's lever-arm compensation, whose gyro
  // difference carries the noise), COM 5.0 mm.
  EXPECT_LT(noisy.attitude_error_max, 0.5 * kDegree);
  EXPECT_LT(noisy.com_error_max, 0.0055);
  p.sensors.gyro_bias = {0.0087, -0.0087, 0.005};  // 0.5 deg/s
  p.sensors.accelerometer_bias = {0.05, -0.05, 0.05};
  const SensingMetrics biased = sensing_of_walk("walk-forward", p);
  // The tilt axes' bias is pulled in only while walking, slowly: reached 1.9 deg, COM 9.9 mm (the
  // accelerometer's bias alone tilts its "up" by 0.4 deg, which no filter can see).
  EXPECT_LT(biased.attitude_error_max, 2.0 * kDegree);
  EXPECT_LT(biased.com_error_max, 0.010);
}

// On a floor tilted under soles set down level the robot rocks on them through the settling; the
// accelerometer's lever arm takes the rocking out (rocking_reading above). Without it (measured on
// these walks) the estimate started 5.9 deg (roll) and 2.9 deg (pitch) off, the COM estimate 26
// and 17 mm; in the unpushed tilted-floor trials the online walks started from a COM estimate up
// to 37 mm off (docs/stabilisers.md "Stabilisers").
TEST(AttitudeEstimator, OnATiltedFloorTheSettlingRockingIsNotTakenForGravity) {
  const auto model = test::shipped_robot();
  const test::PlannedScenario walk = test::planned("walk-forward");
  for (const double axis_deg : {0.0, 90.0}) {  // roll, then pitch
    SimulatedDrive sim(model);
    ModelPerturbation p;
    p.floor_tilt = 1.6 * kDegree;
    p.floor_tilt_axis = axis_deg * kDegree;
    sim.robot.perturb(p);
    DriveSettings settings;
    settings.estimator.kind = ComEstimatorKind::Kinematic;
    const DriveResult& r = sim.drive.playback(walk.run.plans, settings);
    ASSERT_EQ(r.end, DriveEnd::Completed) << "axis " << axis_deg << " deg";
    const DriveSample& first = r.samples.front();
    const double settled = first.estimated_orientation.angularDistance(first.base_orientation);
    const SensingMetrics m = measure_drive(*model, r, sim.robot.contact_threshold()).sensing;
    std::cout << fmt::format("floor tilted 1.6 deg about {:.0f} deg: attitude error {:.2f} deg after settling, "
                             "max {:.2f} over the walk; COM error max {:.1f} mm\n",
                             axis_deg, settled / kDegree, m.attitude_error_max / kDegree, 1e3 * m.com_error_max);
    // Reached: 0.37 and 0.78 deg settled; over the walk 0.56 and 2.03 deg (pitch: the walking
    // filter's slow pull on the slope, not the settling), COM 13.1 and 6.4 mm.
    EXPECT_LT(settled, 1.0 * kDegree) << "axis " << axis_deg << " deg";
    EXPECT_LT(m.attitude_error_max, 2.5 * kDegree) << "axis " << axis_deg << " deg";
    EXPECT_LT(m.com_error_max, 0.015) << "axis " << axis_deg << " deg";
  }
}

}  // namespace
}  // namespace pedilab

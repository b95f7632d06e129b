// Contact from the foot sensors: the detector's hysteresis and dwell on a synthetic force signal,
// and the landings it gives on the paper's walks (every planned touchdown found, its timing
// against the seam, its impact; the bounces), with the walk-long figures the issue quotes
// (bcr, playback: the left foot down 29 ms before its seam, the floor's force at 2.0 x the weight).
#include <gtest/gtest.h>

#include <cmath>
#include <iostream>
#include <vector>

#include <fmt/format.h>

#include "core/driver/contact_detector.hpp"
#include "core/driver/drive_metrics.hpp"
#include "core/driver/simulated_drive.hpp"
#include "experiments/drive/drive_output.hpp"
#include "tests/drive/drive_fixtures.hpp"

namespace pedilab {
namespace {

RobotMeasurement with_left_force(double t, double fz) {
  RobotMeasurement m;
  m.time = t;
  m.left.wrench.force.z() = fz;
  m.right.wrench.force.z() = 50.0;
  return m;
}

TEST(ContactDetector, SwitchesWithHysteresisAndDatesEachEventAtItsCrossing) {
  ContactDetectorSettings settings;
  settings.lift_off_dwell = 0.0;
  ContactDetector detector(100.0, settings);  // on at 5 N, off at 2 N
  EXPECT_EQ(detector.on_threshold(), 5.0);
  EXPECT_EQ(detector.off_threshold(), 2.0);
  detector.start(with_left_force(0.0, 0.0));
  EXPECT_FALSE(detector.in_contact(StepFoot::Left));
  EXPECT_TRUE(detector.in_contact(StepFoot::Right));
  // A force rising through the band, rippling inside it (no chatter), then falling below it.
  const std::vector<std::pair<double, bool>> signal{{1.0, false}, {4.9, false}, {5.1, true}, {2.5, true}, {4.0, true},
                                                    {2.1, true},  {1.9, false}, {4.0, false}, {4.9, false}, {6.0, true}};
  for (std::size_t k = 0; k < signal.size(); ++k) {
    const double t = 0.001 * static_cast<double>(k + 1);
    detector.update(with_left_force(t, signal[k].first));
    EXPECT_EQ(detector.in_contact(StepFoot::Left), signal[k].second) << k;
  }
  EXPECT_DOUBLE_EQ(detector.touchdown_time(StepFoot::Left), 0.010);
  EXPECT_TRUE(detector.touched_down(StepFoot::Left));
  EXPECT_DOUBLE_EQ(detector.lift_off_time(StepFoot::Left), 0.007);
  EXPECT_TRUE(detector.in_contact(StepFoot::Right));
}

TEST(ContactDetector, TheLiftOffDwellIgnoresABounceAndDatesARealLiftOffAtItsCrossing) {
  ContactDetector detector(100.0);  // 10 ms lift-off dwell, none for a touchdown
  detector.start(with_left_force(0.0, 40.0));
  const auto run = [&](double from, double to, double fz) {
    for (double t = from; t < to - 1e-12; t += 0.001) detector.update(with_left_force(t, fz));
  };
  run(0.001, 0.020, 40.0);
  run(0.020, 0.026, 0.0);  // a 6 ms bounce: no lift-off
  EXPECT_TRUE(detector.in_contact(StepFoot::Left));
  run(0.026, 0.100, 40.0);
  run(0.100, 0.109, 0.0);  // 9 samples below: still pending
  EXPECT_TRUE(detector.in_contact(StepFoot::Left));
  run(0.109, 0.112, 0.0);
  EXPECT_FALSE(detector.in_contact(StepFoot::Left));
  EXPECT_DOUBLE_EQ(detector.lift_off_time(StepFoot::Left), 0.100);
  run(0.112, 0.113, 6.0);  // a touchdown counts at once
  EXPECT_TRUE(detector.in_contact(StepFoot::Left));
  EXPECT_DOUBLE_EQ(detector.touchdown_time(StepFoot::Left), 0.112);
}

TEST(ContactDetector, RefusesBadSettings) {
  EXPECT_THROW(ContactDetector(100.0, {0.01, 0.02, 0.0, 0.0}), std::invalid_argument);  // off above on
  EXPECT_THROW(ContactDetector(100.0, {0.05, 0.0, 0.0, 0.0}), std::invalid_argument);
  EXPECT_THROW(ContactDetector(100.0, {0.05, 0.02, -1.0, 0.0}), std::invalid_argument);
  EXPECT_THROW(ContactDetector(0.0), std::invalid_argument);
}

LandingMetrics landings(const std::string& scenario) {
  const auto model = test::shipped_robot();
  const test::PlannedScenario walk = test::planned(scenario);
  SimulatedDrive sim(model);
  const DriveResult& r = sim.drive.playback(walk.run.plans, DriveSettings{});
  EXPECT_EQ(r.end, DriveEnd::Completed);
  const LandingMetrics m = measure_drive(*model, r, sim.robot.contact_threshold()).landings;
  std::cout << scenario << ":\n";
  for (const Touchdown& t : m.touchdowns) {
    std::cout << fmt::format("  interval {} {}: lift-off {:.3f} s, down {:.3f} s ({:+.0f} ms against {:.3f} s), impact "
                             "{:.2f} x weight on the foot, {:.2f} x in all\n",
                             t.interval, to_string(t.foot), t.lift_off_time, t.measured_time, 1e3 * t.timing_error(),
                             t.planned_time, t.peak_force / (model->total_mass() * model->gravity()),
                             t.peak_total_force / (model->total_mass() * model->gravity()));
  }
  std::cout << fmt::format("  timing error mean {:+.1f} ms, largest {:+.0f} ms; impact max {:.2f} (all {:.2f}) x weight; "
                           "{} bounces, {:.0f} ms\n",
                           1e3 * m.timing_error_mean, 1e3 * m.timing_error_max, m.peak_force_max, m.peak_total_force_max,
                           m.bounces, 1e3 * m.bounce_time);
  return m;
}

TEST(Landings, EveryPlannedTouchdownOfTheForwardWalkIsFoundEarlyByTensOfMilliseconds) {
  const LandingMetrics m = landings("walk-forward");
  ASSERT_EQ(m.touchdowns.size(), 4u);
  EXPECT_EQ(m.landed, 4);
  EXPECT_EQ(m.missed, 0);
  const StepFoot feet[] = {StepFoot::Left, StepFoot::Right, StepFoot::Left, StepFoot::Right};
  for (std::size_t k = 0; k < m.touchdowns.size(); ++k) {
    const Touchdown& t = m.touchdowns[k];
    EXPECT_EQ(t.foot, feet[k]);
    EXPECT_DOUBLE_EQ(t.planned_time, 0.5 * static_cast<double>(k + 1));
    EXPECT_LT(t.lift_off_time, t.measured_time);
    // Reached: -18, -21, -24, -19 ms (the swing foot's ankle servo sags: it lands early).
    EXPECT_LT(t.timing_error(), -0.010) << k;
    EXPECT_GT(t.timing_error(), -0.035) << k;
    EXPECT_DOUBLE_EQ(t.peak_force, t.peak_sensed_force) << "UT-mu2's massless feet: the sensor reads the contact";
  }
  // Reached: 1.45 x the weight on the landing foot at most.
  EXPECT_GT(m.peak_force_max, 1.0);
  EXPECT_LT(m.peak_force_max, 2.0);
}

TEST(Landings, OnWalkLongTheLeftFootLands29MsEarlyAndTheFloorPushesTwiceTheWeight) {
  const LandingMetrics m = landings("walk-long");
  ASSERT_EQ(m.touchdowns.size(), 14u);
  EXPECT_EQ(m.missed, 0);
  const Touchdown& first = m.touchdowns.front();
  EXPECT_EQ(first.foot, StepFoot::Left);
  EXPECT_NEAR(first.timing_error(), -0.029, 1.5e-3);
  EXPECT_NEAR(m.timing_error_max, -0.029, 1.5e-3);
  EXPECT_NEAR(first.peak_total_force / (test::shipped_robot()->total_mass() * test::shipped_robot()->gravity()), 2.0, 0.1);
  EXPECT_NEAR(m.peak_total_force_max, 2.0, 0.1);
  EXPECT_GT(m.bounces, 0) << "both feet off the floor for a few milliseconds";
  EXPECT_LT(m.bounce_max, 0.005);
}

// A walk measured by hand: the seam, the lift-off and the touchdown of a two-interval record.
TEST(Landings, ARecordedStepIsMeasuredFromItsContactStates) {
  DriveResult r;
  r.control_period = 0.001;
  r.intervals.resize(2);
  r.intervals[0] = {};
  r.intervals[0].index = 0;
  r.intervals[0].T = 0.01;
  r.intervals[0].foot = StepFoot::Right;
  r.intervals[1].index = 1;
  r.intervals[1].start_time = 0.01;
  r.intervals[1].T = 0.01;
  r.intervals[1].foot = StepFoot::Stay;
  for (int k = 1; k <= 20; ++k) {
    DriveSample& s = r.samples.emplace_back();
    s.planned.t = 0.001 * k;
    s.interval = k <= 10 ? 0 : 1;
    const bool right_down = k < 3 || k >= 9;
    s.contact = {true, right_down};
    s.contact_since = {-1.0, right_down ? (k < 3 ? -1.0 : 0.0085) : 0.0025};
    s.left_force = 30.0;
    s.right_force = right_down ? (k == 12 ? 90.0 : 30.0) : 0.0;
    s.right_sensed_force = s.right_force - 1.0;
    s.left_sensed_force = s.left_force - 1.0;
  }
  const LandingMetrics m = measure_landings(r, 60.0);
  ASSERT_EQ(m.touchdowns.size(), 1u);
  const Touchdown& t = m.touchdowns[0];
  EXPECT_EQ(t.foot, StepFoot::Right);
  EXPECT_DOUBLE_EQ(t.planned_time, 0.01);
  EXPECT_DOUBLE_EQ(t.lift_off_time, 0.0025);
  EXPECT_DOUBLE_EQ(t.measured_time, 0.0085);
  EXPECT_NEAR(t.timing_error(), -0.0015, 1e-15);
  EXPECT_EQ(t.peak_force, 90.0);
  EXPECT_EQ(t.peak_sensed_force, 89.0);
  EXPECT_EQ(t.peak_total_force, 120.0);
  EXPECT_DOUBLE_EQ(m.peak_force_max, 1.5);
  EXPECT_EQ(m.bounces, 0);
}

// A sole that falls back onto the floor just after it left (before the swing's midpoint) has not
// landed: the landing is the touchdown after it, and the retouch is counted.
TEST(Landings, ARetouchJustAfterTheLiftOffIsNotTheLanding) {
  DriveResult r;
  r.control_period = 0.001;
  r.intervals.resize(1);
  r.intervals[0].index = 0;
  r.intervals[0].T = 0.02;
  r.intervals[0].foot = StepFoot::Right;
  for (int k = 1; k <= 25; ++k) {
    DriveSample& s = r.samples.emplace_back();
    s.planned.t = 0.001 * k;
    // down, lifts off at 2.5 ms, retouches at 4.5 ms (before the midpoint 11.25 ms), off again at
    // 6.5 ms, lands at 18.5 ms
    const bool down = k < 3 || (k >= 5 && k < 7) || k >= 19;
    const double since = k < 3 ? -1.0 : k < 5 ? 0.0025 : k < 7 ? 0.0045 : k < 19 ? 0.0065 : 0.0185;
    s.contact = {true, down};
    s.contact_since = {-1.0, since};
    s.left_force = 30.0;
    s.right_force = down ? 30.0 : 0.0;
  }
  const LandingMetrics m = measure_landings(r, 60.0);
  ASSERT_EQ(m.touchdowns.size(), 1u);
  EXPECT_DOUBLE_EQ(m.touchdowns[0].lift_off_time, 0.0025);
  EXPECT_DOUBLE_EQ(m.touchdowns[0].measured_time, 0.0185);
  EXPECT_EQ(m.lift_off_retouches, 1);
  EXPECT_EQ(m.landed, 1);
}

// A drive that ends before a step lands (an IK stop) still writes its footsteps: the missing
// figures are "nan", as documented, never a refused non-finite number.
TEST(Landings, AStepThatNeverLandedIsWrittenWithNan) {
  DriveMetrics metrics;
  Touchdown t;
  t.interval = 3;
  t.foot = StepFoot::Left;
  t.planned_time = 2.1;
  t.lift_off_time = 1.8;
  metrics.landings.touchdowns.push_back(t);
  const Table table = footsteps_table(DriveResult{}, metrics, 60.0, "none");
  ASSERT_EQ(table.rows.size(), 1u);
  EXPECT_EQ(std::get<double>(table.rows[0][3]), 1.8);
  const std::size_t placement = 12;  // the foot placement's columns follow the touchdown's
  ASSERT_EQ(table.header[placement], "commanded_x");
  for (std::size_t c = 4; c < placement; ++c) {
    EXPECT_EQ(std::get<std::string>(table.rows[0][c]), "nan") << table.header[c];
  }
}

}  // namespace
}  // namespace pedilab

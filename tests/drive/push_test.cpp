// Pushes: an impulse in a direction maps onto a Push exactly (the impulse applied is force x
// duration, aligned with the control periods or not), and on the paper's forward walk with bcr a
// push large enough fells the robot while the zero push does not, in playback and online.
#include <gtest/gtest.h>

#include <cmath>
#include <iostream>
#include <numbers>

#include "core/driver/simulated_drive.hpp"
#include "tests/drive/drive_fixtures.hpp"

namespace pedilab {
namespace {

// How the experiment runner builds a push of impulse J [N s] in direction theta over `duration`.
Push impulse_push(double start, double duration, double impulse, double theta) {
  return {start, duration, impulse / duration * Eigen::Vector2d(std::cos(theta), std::sin(theta))};
}

Eigen::Vector2d applied_impulse(const DriveResult& r) {
  Eigen::Vector2d sum = Eigen::Vector2d::Zero();
  for (const DriveSample& s : r.samples) sum += s.push * r.control_period;
  return sum;
}

TEST(Push, AnImpulseInADirectionIsAppliedExactlyAlignedWithTheControlPeriodsOrNot) {
  const auto model = test::shipped_robot();
  const test::PlannedScenario walk = test::planned("walk-forward");
  SimulatedDrive sim(model);
  const double theta = 0.7, impulse = 0.8;  // [rad], [N s]: gentle, the walk goes on
  const Eigen::Vector2d expected = impulse * Eigen::Vector2d(std::cos(theta), std::sin(theta));
  DriveSettings settings;
  settings.pushes = {impulse_push(0.6, 0.1, impulse, theta)};  // 100 whole periods
  const DriveResult& aligned = sim.drive.playback(walk.run.plans, settings);
  EXPECT_LT((applied_impulse(aligned) - expected).norm(), 1e-12);
  int pushed = 0;
  for (const DriveSample& s : aligned.samples) {
    if (s.push.isZero(0.0)) continue;
    ++pushed;
    EXPECT_EQ(s.push, settings.pushes[0].force) << "t = " << s.planned.t << ": a whole period, the whole force";
  }
  EXPECT_EQ(pushed, 100);
  // Starting and ending inside control periods, shorter than one of them, or two overlapping.
  for (const std::vector<Push>& pushes :
       {std::vector<Push>{impulse_push(0.6004, 0.0507, impulse, theta)},
        std::vector<Push>{impulse_push(0.6002, 0.0003, impulse, theta)},
        std::vector<Push>{impulse_push(0.6, 0.05, 0.5 * impulse, theta), impulse_push(0.62, 0.0333, 0.5 * impulse, theta)}}) {
    settings.pushes = pushes;
    const DriveResult& r = sim.drive.playback(walk.run.plans, settings);
    EXPECT_LT((applied_impulse(r) - expected).norm(), 1e-12) << pushes[0].start << " + " << pushes[0].duration;
  }
}

class PushOnTheForwardWalk : public ::testing::TestWithParam<const char*> {
 protected:
  const DriveResult& drive(const Push& push) {
    DriveSettings settings;
    settings.pushes = {push};
    if (std::string(GetParam()) == "playback") return sim_.drive.playback(walk_.run.plans, settings);
    return sim_.drive.online(*walk_.planner, *walk_.workspace, walk_.scenario.initial, walk_.scenario.steps, settings);
  }
  test::PlannedScenario walk_ = test::planned("walk-forward");
  SimulatedDrive sim_{test::shipped_robot()};
};

TEST_P(PushOnTheForwardWalk, ALargeImpulseFellsTheRobotAndTheZeroPushDoesNot) {
  // Mid-walk: the third step (1.0 to 1.5 s), sideways, where the stance is narrowest.
  const DriveResult& calm = drive(impulse_push(1.2, 0.1, 0.0, std::numbers::pi / 2));
  EXPECT_EQ(calm.end, DriveEnd::Completed) << (calm.fall ? calm.fall->detail : calm.failure);
  EXPECT_TRUE(applied_impulse(calm).isZero(0.0));
  const DriveResult& hard = drive(impulse_push(1.2, 0.1, 10.0, std::numbers::pi / 2));  // 1.5 m/s on 6.7 kg
  ASSERT_EQ(hard.end, DriveEnd::Fell) << GetParam();
  ASSERT_TRUE(hard.fall.has_value());
  EXPECT_GT(hard.fall->time, 1.2);
  EXPECT_LT(hard.fall->time, 2.6) << "before the walk's end";
  std::cout << GetParam() << ": 10 N s sideways at t = 1.2 s: fell at " << hard.fall->time << " s (" << hard.fall->detail
            << ")\n";
}

INSTANTIATE_TEST_SUITE_P(Modes, PushOnTheForwardWalk, ::testing::Values("playback", "online"));

}  // namespace
}  // namespace pedilab

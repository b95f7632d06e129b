// The task error against the commanded motion (core/driver/task_metrics.hpp): on hand-made samples,
// each landed step's sole against its commanded placement 50 ms after touchdown, the DCM at rest
// against the midpoint of the commanded final footholds, the time to rest; none where the motion
// was not driven to its end; and on the paper's walk driven online, feet landing where commanded.
#include <gtest/gtest.h>

#include <cmath>

#include "core/driver/simulated_drive.hpp"
#include "core/driver/task_metrics.hpp"
#include "tests/drive/drive_fixtures.hpp"

namespace pedilab {
namespace {

// One step of the left foot commanded to (0.1, 0.05), landing at t = 0.4 s; the hold from 0.5 s.
DriveResult one_step() {
  DriveResult r;
  r.control_period = 0.01;
  IntervalRecord step;
  step.index = 0;
  step.foot = StepFoot::Left;
  step.commanded_target = {0.1, 0.05, 0.0};
  step.finished = true;
  r.intervals.push_back(step);
  for (int k = 1; k <= 100; ++k) {
    DriveSample s;
    s.planned.t = 0.01 * k;
    s.right_sole = {0.0, -0.05, 0.0};
    // The left sole lands 3 mm short and 4 mm wide of its target, and slides 1 mm later.
    s.left_sole = s.planned.t < 0.4 ? Eigen::Vector3d(0.0, 0.05, 0.0)
                : s.planned.t < 0.6 ? Eigen::Vector3d(0.097, 0.054, 0.0)
                                    : Eigen::Vector3d(0.098, 0.054, 0.0);
    s.holding = s.planned.t >= 0.5;
    s.com.position = {0.05, 0.0, 0.29};
    // Moving until 0.7 s, at rest after: 0.2 s to rest from the hold's start.
    s.com.velocity = {s.planned.t < 0.7 ? 0.1 : 0.01, 0.0, 0.0};
    r.samples.push_back(s);
  }
  return r;
}

LandingMetrics one_touchdown() {
  LandingMetrics l;
  Touchdown t;
  t.interval = 0;
  t.foot = StepFoot::Left;
  t.planned_time = 0.4;
  t.measured_time = 0.4;
  l.touchdowns.push_back(t);
  l.landed = 1;
  return l;
}

TEST(TaskMetrics, AgainstTheCommandedPlacementAndStop) {
  const auto model = test::shipped_robot();
  const DriveResult r = one_step();
  const TaskMetrics m = measure_task(*model, r, one_touchdown());
  EXPECT_EQ(m.touchdowns, 1);
  EXPECT_NEAR(m.touchdown_error_max, 0.005, 1e-12) << "(-3, 4) mm at 50 ms after the touchdown";
  EXPECT_NEAR(m.touchdown_error_mean, 0.005, 1e-12);
  // At rest: the DCM (COM 0.05 + 0.01 / omega) from the midpoint of (0.1, 0.05) and (0, -0.05).
  const double omega = std::sqrt(model->gravity() / 0.29);
  EXPECT_NEAR(m.rest_error, 0.01 / omega, 1e-12);
  EXPECT_NEAR(m.time_to_rest, 0.2, 1e-12);
}

TEST(TaskMetrics, NoneWhereNotMeasured) {
  const auto model = test::shipped_robot();
  DriveResult still_moving = one_step();
  for (DriveSample& s : still_moving.samples) s.com.velocity.x() = 0.1;
  const TaskMetrics moving = measure_task(*model, still_moving, one_touchdown());
  EXPECT_TRUE(std::isnan(moving.time_to_rest)) << "never at rest in the hold";
  EXPECT_FALSE(std::isnan(moving.rest_error));
  DriveResult fell = one_step();
  fell.end = DriveEnd::Fell;
  const TaskMetrics fallen = measure_task(*model, fell, one_touchdown());
  EXPECT_TRUE(std::isnan(fallen.rest_error)) << "the motion was not driven to its end";
  EXPECT_TRUE(std::isnan(fallen.time_to_rest));
  const TaskMetrics no_landing = measure_task(*model, one_step(), LandingMetrics{});
  EXPECT_EQ(no_landing.touchdowns, 0);
  EXPECT_TRUE(std::isnan(no_landing.touchdown_error_max));
  EXPECT_TRUE(std::isnan(measure_task(*model, DriveResult{}, LandingMetrics{}).rest_error));
}

// Driven online, unpushed, without a stepping layer: the feet land within millimetres of the
// commanded placements and the robot comes to rest over its final footholds within the hold.
TEST(TaskMetrics, DrivenTheFeetLandWhereCommandedAndTheRobotComesToRest) {
  test::PlannedScenario walk = test::planned("walk-forward");
  SimulatedDrive sim(test::shipped_robot());
  const DriveResult& r = sim.drive.online(*walk.planner, *walk.workspace, walk.scenario.initial, walk.scenario.steps, {});
  ASSERT_EQ(r.end, DriveEnd::Completed) << r.failure;
  const TaskMetrics m = measure_task(*test::shipped_robot(), r, measure_landings(r, 1.0));
  EXPECT_GT(m.touchdowns, 0);
  EXPECT_LT(m.touchdown_error_max, 0.005) << "[m] (measured 1.5 mm, bcr)";
  EXPECT_LT(m.rest_error, 0.01) << "[m] (measured 0.5 mm)";
  EXPECT_FALSE(std::isnan(m.time_to_rest));
}

}  // namespace
}  // namespace pedilab

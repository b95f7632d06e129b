// The floor perturbations of the simulated robot: the floor plane tilted about a horizontal axis
// (the robot set down on it, standing), and a box step under one foot's footholds (the foot walks
// on it, the other never touches it); the perturbation replaced by the next one.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "core/driver/fall_detector.hpp"
#include "core/driver/simulated_drive.hpp"
#include "experiments/run/trials/trial_conditions.hpp"
#include "tests/drive/drive_fixtures.hpp"

namespace pedilab {
namespace {

using RowMajor3 = Eigen::Matrix<double, 3, 3, Eigen::RowMajor>;

int floor_geom(const mjModel* m) {
  for (int g = 0; g < m->ngeom; ++g) {
    if (m->geom_bodyid[g] == 0 && m->geom_type[g] == mjGEOM_PLANE) return g;
  }
  return -1;
}

// The least height of a sole corner above the floor plane.
double lowest_corner(const MujocoRobot& robot) {
  const mjModel* m = robot.mj_model();
  const mjData* d = robot.mj_data();
  const int floor = floor_geom(m);
  const Eigen::Vector3d normal = Eigen::Map<const RowMajor3>(d->geom_xmat + 9 * floor).col(2);
  const Eigen::Map<const Eigen::Vector3d> origin(d->geom_xpos + 3 * floor);
  double lowest = INFINITY;
  for (StepFoot foot : {StepFoot::Left, StepFoot::Right}) {
    const SoleRectangle& sole = robot.model().settings().foot(foot).sole;
    const int body = robot.model().foot_body(foot);
    for (double x : {sole.x.lower, sole.x.upper}) {
      for (double y : {sole.y.lower, sole.y.upper}) {
        const Eigen::Vector3d corner = Eigen::Map<const Eigen::Vector3d>(d->xpos + 3 * body) +
                                       Eigen::Map<const RowMajor3>(d->xmat + 9 * body) * Eigen::Vector3d(x, y, sole.z);
        lowest = std::min(lowest, normal.dot(corner - origin));
      }
    }
  }
  return lowest;
}

TEST(FloorTilt, TheRobotIsSetDownOnTheTiltedFloorAndStands) {
  const auto model = test::shipped_robot();
  MujocoRobot robot(model);
  ModelPerturbation p;
  p.floor_tilt = 2.0 * std::numbers::pi / 180.0;
  p.floor_tilt_axis = 0.0;  // about +x: the floor rises toward +y
  robot.perturb(p);
  const Eigen::Vector3d normal =
      Eigen::Map<const RowMajor3>(robot.mj_data()->geom_xmat + 9 * floor_geom(robot.mj_model())).col(2);
  EXPECT_NEAR(normal.y(), -std::sin(p.floor_tilt), 1e-12);
  EXPECT_NEAR(normal.z(), std::cos(p.floor_tilt), 1e-12);
  robot.reset(test::nominal_on_floor(model));
  EXPECT_NEAR(lowest_corner(robot), 0.0, 1e-12) << "set down: the lowest corner on the plane";
  FallDetector detector(*model, FallSettings{});
  detector.start(robot.measurement().com.position.z(), robot.ground_height());
  for (int k = 1; k <= 2000; ++k) {
    robot.step();
    ASSERT_FALSE(detector.check(robot.measurement(), 0.001 * k)) << k;
  }
  const RobotMeasurement& m = robot.measurement();
  EXPECT_GT(m.left.normal_force, 0.2 * model->total_mass() * model->gravity());
  EXPECT_GT(m.right.normal_force, 0.2 * model->total_mass() * model->gravity());
  // The next perturbation replaces it: the floor level again.
  robot.perturb(ModelPerturbation{});
  EXPECT_EQ(Eigen::Map<const RowMajor3>(robot.mj_data()->geom_xmat + 9 * floor_geom(robot.mj_model())).col(2),
            Eigen::Vector3d::UnitZ());
}

TEST(FloorStep, LiesUnderOneFootsFootholdsAndTheFootWalksOnIt) {
  const auto model = test::shipped_robot();
  const test::PlannedScenario walk = test::planned("walk-forward");
  const std::optional<FloorStep> step = floor_step_under(walk.scenario, StepFoot::Left, 0.004, model->sole_geometry());
  ASSERT_TRUE(step);
  // The left foot's 5 cm steps are shorter than its sole: its first landing (x 0.05) overlaps its
  // start, its second (x 0.15) is clear of the first. The box lies under the second sole (and
  // 10 mm around it, but 1 mm short of the first), clear of every right sole.
  const double half_length = 0.5 * model->sole_geometry().length, half_width = 0.5 * model->sole_geometry().width;
  EXPECT_NEAR(step->min.x(), 0.05 + half_length + 0.001, 1e-12);
  EXPECT_NEAR(step->max.x(), 0.15 + half_length + 0.01, 1e-12);
  EXPECT_NEAR(step->min.y(), 0.047 - half_width - 0.01, 1e-12);
  EXPECT_NEAR(step->max.y(), 0.047 + half_width + 0.01, 1e-12);
  EXPECT_GT(step->min.y(), -0.047 + half_width);
  EXPECT_FALSE(floor_step_under(walk.scenario, StepFoot::Left, 0.004, {10.0, 0.07})) << "no room: none";

  SimulatedDrive sim(model);
  ModelPerturbation p;
  p.floor_step = step;
  sim.robot.perturb(p);
  const DriveResult& r = sim.drive.playback(walk.run.plans, DriveSettings{});
  // Before its second landing (planned at 1.5 s, measured at 1.46 s) the left foot stands on the
  // floor; after it, loaded, on the 4 mm step (its sole centre 3.5-7 mm up: the unstabilised foot
  // lands tilted and rocks; later it lifts off repeatedly, which is what the stabilisers are for).
  int on_step = 0;
  for (const DriveSample& s : r.samples) {
    if (s.left_force < 10.0) continue;
    if (s.planned.t > 0.55 && s.planned.t < 0.98) {
      EXPECT_NEAR(s.left_sole.z(), 0.0, 0.001) << s.planned.t;
    }
    if (s.planned.t > 1.47 && s.planned.t < 1.62) {
      EXPECT_GT(s.left_sole.z(), 0.0035) << s.planned.t;
      EXPECT_LT(s.left_sole.z(), 0.007) << s.planned.t;
      ++on_step;
    }
  }
  EXPECT_GT(on_step, 100) << "the left foot stood on the step";
}

}  // namespace
}  // namespace pedilab

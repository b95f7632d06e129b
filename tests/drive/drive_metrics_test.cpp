// The driven ZMP's margin figures on a hand-made record: the measured ZMP steps out of the planned
// support region for a known time and depth between control samples, and a seam that switches
// the planned region between two samples counts from the step it ends.
#include <gtest/gtest.h>

#include <cmath>

#include "core/driver/drive_metrics.hpp"
#include "tests/support/shipped_robot.hpp"

namespace pedilab {
namespace {

// Control samples 1 ms apart in double support between soles at y = +-0.05, measured ZMPs on
// the x axis at the given offsets from the front edge of the hull.
DriveResult record(const RobotModel& model, const std::vector<double>& beyond_edge) {
  DriveResult r;
  r.control_period = 0.001;
  const double edge = 0.5 * model.sole_geometry().length;
  for (std::size_t k = 0; k < beyond_edge.size(); ++k) {
    DriveSample& s = r.samples.emplace_back();
    s.planned.t = 0.001 * static_cast<double>(k + 1);
    s.planned.feet.left = {0, 0.05, 0};
    s.planned.feet.right = {0, -0.05, 0};
    s.zmp = {edge + beyond_edge[k], 0.0};
    s.zmp_defined = true;
  }
  r.torques = Eigen::MatrixXd::Zero(static_cast<Eigen::Index>(model.joints().size()),
                                    static_cast<Eigen::Index>(beyond_edge.size()));
  return r;
}

TEST(DriveMetrics, TheMarginIsLinearBetweenControlSamples) {
  const auto model = test::shipped_robot();
  // Margins 0.001, -0.002, -0.002, 0.001: the steps ending at the 2nd and 4th sample cross the
  // edge after / before 1/3 of their 1 ms (triangles 2/3 ms by 2 mm), the 3rd is outside (2 mm).
  const DriveResult r = record(*model, {-0.001, 0.002, 0.002, -0.001});
  const DriveMetrics m = measure_drive(*model, r, 1.0);
  const double triangle = 0.001 * 2.0 / 3.0;
  EXPECT_NEAR(m.zmp_margin.violation_time, 0.001 + 2.0 * triangle, 1e-15);
  EXPECT_NEAR(m.zmp_margin.violation_integral, 0.001 * 0.002 + 2.0 * 0.5 * triangle * 0.002, 1e-17);
  EXPECT_NEAR(m.zmp_margin.min, -0.002, 1e-15);
  EXPECT_DOUBLE_EQ(m.zmp_margin.min_time, 0.002);
  EXPECT_LT(m.zmp_margin.p5, 0.0);
}

TEST(DriveMetrics, AStepWithoutAZmpCountsAsOutside) {
  const auto model = test::shipped_robot();
  DriveResult r = record(*model, {-0.001, -0.001, -0.001, -0.001});
  r.samples[2].zmp_defined = false;  // the floor carries nothing at the 3rd sample
  const DriveMetrics m = measure_drive(*model, r, 1.0);
  EXPECT_NEAR(m.zmp_margin.violation_time, 0.002, 1e-15) << "the two steps next to it";
  EXPECT_EQ(m.zmp_margin.violation_integral, 0.0);
}

TEST(DriveMetrics, EachStepIsMeasuredAgainstTheRegionPlannedForItsEnd) {
  // At the 3rd sample the plan lifts the right foot: from then on only the left sole supports,
  // y in [0.05 - w/2, 0.05 + w/2]; the ZMP on y = 0 is w/2 - 0.05 outside it.
  const auto model = test::shipped_robot();
  DriveResult r = record(*model, {-0.01, -0.01, -0.01, -0.01});
  for (std::size_t k = 2; k < 4; ++k) {
    r.samples[k].planned.phase = SupportPhase::Single;
    r.samples[k].planned.support = StepFoot::Left;
  }
  const DriveMetrics m = measure_drive(*model, r, 1.0);
  const double depth = 0.05 - 0.5 * model->sole_geometry().width;
  ASSERT_GT(depth, 0.0);
  EXPECT_NEAR(m.zmp_margin.violation_time, 0.002, 1e-15) << "the steps ending at the 3rd and 4th samples";
  EXPECT_NEAR(m.zmp_margin.violation_integral, 0.002 * depth, 1e-15);
}

}  // namespace
}  // namespace pedilab

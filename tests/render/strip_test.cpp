// Snapshot strips: the chosen samples (every period, the first of a seam's two samples), the
// fixed camera framing the whole path, and the strip's PNG with one panel per snapshot.
#include <gtest/gtest.h>

#include <filesystem>
#include <unistd.h>

#include "reports/render/snapshot_strip.hpp"
#include "tests/render/render_support.hpp"
#include "tests/support/shipped_robot.hpp"

namespace pedilab {
namespace {

namespace fs = std::filesystem;

TEST(StripSamples, EveryPeriodTheNearestSampleAndTheFirstOfASeam) {
  const std::vector<double> t = {0.0, 0.1, 0.2, 0.2, 0.3, 0.4, 0.5};
  EXPECT_EQ(samples_every(t, 0.2), (std::vector<std::size_t>{0, 2, 5}));
  EXPECT_EQ(samples_every(t, 0.25), (std::vector<std::size_t>{0, 2, 6}));  // 0.25 -> 0.2 (first), 0.5
  EXPECT_EQ(samples_every(t, 1.0), (std::vector<std::size_t>{0}));
  EXPECT_THROW(samples_every(t, 0.0), std::invalid_argument);
  EXPECT_THROW(samples_every({}, 0.1), std::invalid_argument);
}

// The nominal posture with the base walked along x at 0.2 m/s for 1 s, every 10 ms.
PostureSeries walking_base(const RobotModel& robot) {
  PostureSeries p;
  const int n = 101;
  p.qpos.resize(robot.nq(), n);
  for (int k = 0; k < n; ++k) {
    p.t.push_back(0.01 * k);
    p.qpos.col(k) = robot.nominal_configuration();
    p.qpos(robot.base_qpos(), k) += 0.2 * p.t.back();
  }
  return p;
}

TEST(Strip, CameraFramesTheWholePath) {
  const auto robot = test::shipped_robot();
  const PostureSeries p = walking_base(*robot);
  const CameraView near = frame_path(*robot, p, {640, 480});
  EXPECT_NEAR(near.lookat.x(), robot->nominal_configuration()(robot->base_qpos()) + 0.1, 1e-12);  // the path's middle
  PostureSeries far = p;
  far.qpos.row(robot->base_qpos()) *= 5.0;  // a longer path needs a camera farther away
  EXPECT_GT(frame_path(*robot, far, {640, 480}).distance, near.distance);
}

TEST(Strip, OnePanelPerSnapshotOfTheRenderSize) {
  PEDILAB_SKIP_RENDER_UNDER_SANITIZER();
  const auto robot = test::shipped_robot();
  RobotRenderer renderer(*robot, {160, 120});
  const fs::path png = fs::temp_directory_path() / ("pedilab-strip-" + std::to_string(::getpid()) + ".png");
  const StripReport report = write_snapshot_strip(renderer, *robot, walking_base(*robot), 0.25, png);
  EXPECT_EQ(report.panels, 5);  // 0, 0.25, 0.5, 0.75, 1.0 s
  const test::PngHeader header = test::read_png_header(png);
  EXPECT_TRUE(header.valid);
  EXPECT_EQ(header.width, 5 * 160);
  EXPECT_EQ(header.height, 120);
  fs::remove(png);
}

}  // namespace
}  // namespace pedilab

// One frame of UT-mu2 from MuJoCo's renderer off screen: the image's size, the robot's pixels
// against the empty floor (the same scene with the robot far away), the robot's image moving
// the way the base moves, markers drawn on the floor, and a URDF robot's visual meshes drawn.
#include <gtest/gtest.h>

#include <cstdlib>
#include <filesystem>

#include "reports/render/png_file.hpp"
#include "reports/render/robot_renderer.hpp"
#include "tests/render/render_support.hpp"
#include "tests/support/published_robot.hpp"
#include "tests/support/shipped_robot.hpp"

namespace pedilab {
namespace {

TEST(RenderFrame, RobotIsSeenAgainstTheEmptyFloorAndMovesWithItsBase) {
  PEDILAB_SKIP_RENDER_UNDER_SANITIZER();
  const auto robot = test::shipped_robot();
  RobotRenderer renderer(*robot, {320, 240});
  CameraView side;  // looking along +y: world +x runs to the image's right
  side.azimuth = 90.0;
  side.elevation = -10.0;
  side.lookat = Eigen::Vector3d(0.0, 0.0, 0.2);
  side.distance = 1.2;

  Eigen::VectorXd q = robot->nominal_configuration();
  const RgbImage standing = renderer.render(q, side);
  ASSERT_EQ(standing.width, 320);
  ASSERT_EQ(standing.height, 240);
  ASSERT_EQ(standing.rgb.size(), 320u * 240u * 3u);
  if (const char* keep = std::getenv("PEDILAB_KEEP_RENDERS")) write_png(std::filesystem::path(keep) / "frame.png", standing);

  Eigen::VectorXd away = q;
  away(robot->base_qpos() + 0) += 100.0;  // out of view: the empty floor
  const RgbImage empty = renderer.render(away, side);
  const test::Blob robot_blob = test::difference_blob(standing, empty);
  // The robot (about 0.45 m tall at 1.2 m) covers a few percent of the image.
  EXPECT_GT(robot_blob.pixels, 320 * 240 / 50);
  EXPECT_LT(robot_blob.pixels, 320 * 240 / 2);
  // The empty scene is the light floor and sky of a paper figure, not a black void.
  EXPECT_GT(test::mean_brightness(empty), 170.0);

  Eigen::VectorXd moved = q;
  moved(robot->base_qpos() + 0) += 0.1;
  const test::Blob moved_blob = test::difference_blob(renderer.render(moved, side), empty);
  EXPECT_NEAR(moved_blob.pixels, robot_blob.pixels, 0.3 * robot_blob.pixels);  // same distance, same size
  // 0.1 m at 1.2 m with a 45 deg vertical field of view is about 24 px of a 240 px image.
  EXPECT_GT(moved_blob.centre_x - robot_blob.centre_x, 12.0);
  EXPECT_LT(moved_blob.centre_x - robot_blob.centre_x, 40.0);
  EXPECT_NEAR(moved_blob.centre_y, robot_blob.centre_y, 4.0);
}

TEST(RenderFrame, FloorMarkersAreDrawnInTheirColour) {
  PEDILAB_SKIP_RENDER_UNDER_SANITIZER();
  const auto robot = test::shipped_robot();
  RobotRenderer renderer(*robot, {200, 200});
  CameraView top;
  top.lookat = Eigen::Vector3d(0.0, 0.0, 0.0);
  top.elevation = -90.0;
  top.distance = 1.0;
  Eigen::VectorXd away = robot->nominal_configuration();
  away(robot->base_qpos() + 0) += 100.0;
  FloorMarker red;
  red.position = Eigen::Vector2d(0.0, 0.0);
  red.half_size = Eigen::Vector2d(0.05, 0.05);
  red.rgba = {0.9F, 0.1F, 0.1F, 1.0F};
  const RgbImage image = renderer.render(away, top, {red});
  const std::uint8_t* centre = image.pixel(100, 100);
  EXPECT_GT(centre[0], 150);
  EXPECT_LT(centre[1], 100);
  EXPECT_LT(centre[2], 100);
  const std::uint8_t* corner = image.pixel(5, 5);  // the floor
  EXPECT_GT(corner[1], 150);
}

// The test robot's visual meshes are drawn in their material's colour: its red head (a visual-only
// octahedron above the trunk) shows, where the shipped URDF, without visuals, has nothing red.
TEST(RenderFrame, AUrdfRobotsVisualMeshesAreDrawn) {
  PEDILAB_SKIP_RENDER_UNDER_SANITIZER();
  const auto published = RobotModel::load(test::published_robot_yaml(), {test::published_package_path()});
  const auto shipped = RobotModel::load(std::string(PEDILAB_SOURCE_DIR) + "/models/ut-mu2/robot-urdf.yaml");
  CameraView side;
  side.azimuth = 90.0;
  side.elevation = -10.0;
  side.lookat = Eigen::Vector3d(0.0, 0.0, 0.35);
  side.distance = 1.4;
  const auto red_pixels = [&](const RobotModel& robot, const char* keep_as) {
    RobotRenderer renderer(robot, {240, 240});
    const RgbImage image = renderer.render(robot.nominal_configuration(), side);
    if (const char* keep = std::getenv("PEDILAB_KEEP_RENDERS")) write_png(std::filesystem::path(keep) / keep_as, image);
    int red = 0;
    double height = 0.0;
    for (int y = 0; y < image.height; ++y) {
      for (int x = 0; x < image.width; ++x) {
        const std::uint8_t* p = image.pixel(x, y);
        if (p[0] > 120 && p[1] < 70 && p[2] < 70) {
          ++red;
          height += y;
        }
      }
    }
    return std::pair{red, red > 0 ? height / red : 0.0};
  };
  const auto [head, head_row] = red_pixels(*published, "published-urdf.png");
  const int none = red_pixels(*shipped, "shipped-urdf.png").first;
  // The head: 0.12 m at 1.4 m in a 240 px image with a 45 deg field of view is about 30 px across.
  EXPECT_GT(head, 150);
  EXPECT_EQ(none, 0);
  EXPECT_LT(head_row, 120.0) << "the head is above the image's middle (the trunk's height)";
}

}  // namespace
}  // namespace pedilab

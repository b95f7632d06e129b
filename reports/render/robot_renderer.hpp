#pragma once
// MuJoCo's own renderer (mjr_*, libmujoco 2.2) drawing a robot's postures off screen into RGB
// images: the render copy of the model (render_model.hpp), a free camera, and markers laid on the
// floor (ZMP discs, support soles) added to the scene as decor geoms.
//
// One renderer per thread (its GL context is current on the thread that made it). Rendering
// allocates nothing per frame after construction.

#include <array>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "core/robot/robot_model.hpp"
#include "reports/render/offscreen_context.hpp"
#include "reports/render/render_model.hpp"
#include "reports/render/render_size.hpp"
#include "reports/render/rgb_image.hpp"

namespace pedilab {

// The free camera: where it looks, from how far, and from which direction (MuJoCo's convention:
// azimuth about +z from +x, elevation negative when looking down) [m, deg].
struct CameraView {
  Eigen::Vector3d lookat = Eigen::Vector3d(0.0, 0.0, 0.2);
  double distance = 1.2;
  double azimuth = 60.0;
  double elevation = -18.0;
};

using Rgba = std::array<float, 4>;

// A flat marker on the floor: a disc (half_size.x() its radius) or a thin box (a sole).
struct FloorMarker {
  enum class Shape { Disc, Box } shape = Shape::Disc;
  Eigen::Vector2d position = Eigen::Vector2d::Zero();
  Eigen::Vector2d half_size = Eigen::Vector2d(0.01, 0.01);
  double yaw = 0.0;     // a box's heading about z [rad] (a turned sole)
  double lift = 0.001;  // above the floor [m], so later markers draw over earlier ones
  Rgba rgba{0.0F, 0.0F, 0.0F, 1.0F};
};

class RobotRenderer {
 public:
  // Makes the GL context and MuJoCo's render context. Throws RenderUnavailable without GL,
  // std::invalid_argument for a size outside 16..kMaxRenderSide.
  RobotRenderer(const RobotModel& robot, RenderSize size);
  ~RobotRenderer();
  RobotRenderer(const RobotRenderer&) = delete;
  RobotRenderer& operator=(const RobotRenderer&) = delete;

  RenderSize size() const { return size_; }
  double ground_height() const { return ground_height_; }
  // Makes a body's geoms see-through (alpha), e.g. the feet, so markers under them show.
  void set_body_alpha(int body, float alpha);

  // Renders the robot in posture `qpos` (the robot model's nq) with `markers` and a text label
  // in the top-left corner (empty: none). Throws std::invalid_argument for a non-finite qpos.
  const RgbImage& render(const Eigen::Ref<const Eigen::VectorXd>& qpos, const CameraView& camera,
                         const std::vector<FloorMarker>& markers = {}, const std::string& label = {});

 private:
  void add_marker(const FloorMarker& marker);

  OffscreenContext gl_;  // first: current before MuJoCo's context is made, destroyed last
  RenderSize size_;
  MjModelPtr model_;
  mjData* data_ = nullptr;
  mjvScene scene_{};
  mjvOption option_{};
  mjrContext context_{};
  double ground_height_ = 0.0;
  std::vector<std::uint8_t> bottom_up_;
  RgbImage image_;
};

}  // namespace pedilab

#include "reports/render/robot_renderer.hpp"

#include <cmath>
#include <cstring>
#include <stdexcept>

#include <fmt/format.h>

namespace pedilab {

namespace {

constexpr int kMaxSceneGeoms = 2000;  // the model's geoms, the markers

double floor_height(const mjModel* m) {
  for (int g = 0; g < m->ngeom; ++g) {
    if (m->geom_type[g] == mjGEOM_PLANE && m->geom_bodyid[g] == 0) return m->geom_pos[3 * g + 2];
  }
  return 0.0;
}

}  // namespace

RobotRenderer::RobotRenderer(const RobotModel& robot, RenderSize size) : size_(size) {
  if (size.width < 16 || size.height < 16 || size.width > kMaxRenderSide || size.height > kMaxRenderSide) {
    throw std::invalid_argument(fmt::format("render size {}x{}: each side must be 16 to {} pixels", size.width,
                                            size.height, kMaxRenderSide));
  }
  model_ = load_render_model(robot, size.width, size.height);
  data_ = mj_makeData(model_.get());
  ground_height_ = floor_height(model_.get());
  mjv_defaultOption(&option_);
  mjv_defaultScene(&scene_);
  mjv_makeScene(model_.get(), &scene_, kMaxSceneGeoms);
  mjr_defaultContext(&context_);
  mjr_makeContext(model_.get(), &context_, mjFONTSCALE_150);
  mjr_setBuffer(mjFB_OFFSCREEN, &context_);
  if (context_.currentBuffer != mjFB_OFFSCREEN) {
    mjr_freeContext(&context_);
    mjv_freeScene(&scene_);
    mj_deleteData(data_);
    throw RenderUnavailable("rendering: MuJoCo could not make its offscreen framebuffer");
  }
  bottom_up_.resize(static_cast<std::size_t>(size.width) * static_cast<std::size_t>(size.height) * 3);
  image_ = RgbImage(size.width, size.height);
}

RobotRenderer::~RobotRenderer() {
  mjr_freeContext(&context_);
  mjv_freeScene(&scene_);
  mj_deleteData(data_);
}

void RobotRenderer::set_body_alpha(int body, float alpha) {
  for (int g = 0; g < model_->ngeom; ++g) {
    if (model_->geom_bodyid[g] == body) model_->geom_rgba[4 * g + 3] = alpha;
  }
}

void RobotRenderer::add_marker(const FloorMarker& marker) {
  if (scene_.ngeom >= scene_.maxgeom) return;  // a full scene drops markers, never the robot
  mjvGeom& g = scene_.geoms[scene_.ngeom++];
  const bool disc = marker.shape == FloorMarker::Shape::Disc;
  const mjtNum thickness = 0.0005;
  const mjtNum size[3] = {marker.half_size.x(), disc ? marker.half_size.x() : marker.half_size.y(), thickness};
  const mjtNum pos[3] = {marker.position.x(), marker.position.y(), ground_height_ + marker.lift + thickness};
  const float rgba[4] = {marker.rgba[0], marker.rgba[1], marker.rgba[2], marker.rgba[3]};
  // MuJoCo's geom frame: a row-major rotation about z by the marker's yaw.
  const mjtNum c = std::cos(marker.yaw), s = std::sin(marker.yaw);
  const mjtNum rotation[9] = {c, -s, 0.0, s, c, 0.0, 0.0, 0.0, 1.0};
  mjv_initGeom(&g, disc ? mjGEOM_CYLINDER : mjGEOM_BOX, size, pos, rotation, rgba);
  g.category = mjCAT_DECOR;
  g.emission = 0.4F;  // markers keep their colour in shadow
  g.transparent = marker.rgba[3] < 1.0F ? 1 : 0;
}

const RgbImage& RobotRenderer::render(const Eigen::Ref<const Eigen::VectorXd>& qpos, const CameraView& camera,
                                      const std::vector<FloorMarker>& markers, const std::string& label) {
  if (qpos.size() != model_->nq || !qpos.allFinite()) {
    throw std::invalid_argument(fmt::format("render: a posture of {} values, finite ones of {} expected", qpos.size(), model_->nq));
  }
  std::memcpy(data_->qpos, qpos.data(), sizeof(mjtNum) * static_cast<std::size_t>(model_->nq));
  mj_kinematics(model_.get(), data_);
  mj_camlight(model_.get(), data_);
  mjvCamera cam;
  mjv_defaultCamera(&cam);
  cam.type = mjCAMERA_FREE;
  for (int i = 0; i < 3; ++i) cam.lookat[i] = camera.lookat(i);
  cam.distance = camera.distance;
  cam.azimuth = camera.azimuth;
  cam.elevation = camera.elevation;
  mjv_updateScene(model_.get(), data_, &option_, nullptr, &cam, mjCAT_ALL, &scene_);
  for (const FloorMarker& m : markers) add_marker(m);
  const mjrRect viewport{0, 0, size_.width, size_.height};
  mjr_setBuffer(mjFB_OFFSCREEN, &context_);
  mjr_render(viewport, &scene_, &context_);
  if (!label.empty()) mjr_text(mjFONT_NORMAL, label.c_str(), &context_, 0.02F, 0.93F, 0.15F, 0.15F, 0.18F);
  mjr_readPixels(bottom_up_.data(), nullptr, viewport, &context_);
  const std::size_t stride = static_cast<std::size_t>(size_.width) * 3;
  for (int y = 0; y < size_.height; ++y) {  // OpenGL's rows run bottom-up
    std::memcpy(image_.pixel(0, y), bottom_up_.data() + stride * static_cast<std::size_t>(size_.height - 1 - y), stride);
  }
  return image_;
}

}  // namespace pedilab

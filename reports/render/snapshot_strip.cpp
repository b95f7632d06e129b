#include "reports/render/snapshot_strip.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <numbers>

#include <fmt/format.h>

#include "reports/render/png_file.hpp"

namespace pedilab {

namespace {

constexpr double kFieldOfViewDeg = 45.0;  // MuJoCo's free camera (visual/global fovy)
constexpr double kRobotWidth = 0.45;       // beside the path, so the robot is never cut [m]

}  // namespace

CameraView frame_path(const RobotModel& model, const PostureSeries& postures, RenderSize size, double azimuth,
                      double elevation) {
  const double az = azimuth * std::numbers::pi / 180.0;
  const Eigen::Vector2d right(std::sin(az), -std::cos(az));  // the image's horizontal on the floor
  const auto base = postures.qpos.middleRows<3>(model.base_qpos());
  const Eigen::Vector3d low = base.rowwise().minCoeff();
  const Eigen::Vector3d high = base.rowwise().maxCoeff();
  double span = 0.0;  // of the path across the image
  for (Eigen::Index k = 0; k < base.cols(); ++k) {
    span = std::max(span, std::abs(right.dot(base.col(k).head<2>() - base.col(0).head<2>())));
  }
  const double height = 1.6 * high.z();  // the trunk's top above the base (UT-mu2: 0.55 m over a 0.38 m base)
  const double tan_half_v = std::tan(0.5 * kFieldOfViewDeg * std::numbers::pi / 180.0);
  const double tan_half_h = tan_half_v * size.width / size.height;
  const double need_v = 0.5 * height / tan_half_v;
  const double need_h = 0.5 * (span + kRobotWidth) / tan_half_h;
  CameraView view;
  view.lookat = Eigen::Vector3d(0.5 * (low.x() + high.x()), 0.5 * (low.y() + high.y()), 0.45 * height);
  view.distance = 1.25 * std::max(need_v, need_h);  // the margin covers the perspective of the near side
  view.azimuth = azimuth;
  view.elevation = elevation;
  return view;
}

StripReport write_snapshot_strip(RobotRenderer& renderer, const RobotModel& model, const PostureSeries& postures,
                                 double every, const std::filesystem::path& png) {
  const auto start = std::chrono::steady_clock::now();
  const std::vector<std::size_t> chosen = samples_every(postures.t, every);
  const CameraView camera = frame_path(model, postures, renderer.size());
  std::vector<RgbImage> panels;
  panels.reserve(chosen.size());
  for (std::size_t k : chosen) {
    const std::string label = fmt::format("t = {:.2f} s", postures.t[k]);
    panels.push_back(renderer.render(postures.qpos.col(static_cast<Eigen::Index>(k)), camera, {}, label));
  }
  write_png(png, side_by_side(panels));
  return {static_cast<int>(chosen.size()),
          std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count()};
}

}  // namespace pedilab

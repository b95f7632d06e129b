#include "reports/render/drive_video.hpp"

#include <chrono>
#include <cmath>
#include <stdexcept>

#include <fmt/format.h>

#include "reports/render/posture_series.hpp"
#include "reports/render/video_sink.hpp"

namespace pedilab {

namespace {

constexpr Rgba kPlannedZmp{0.10F, 0.32F, 0.90F, 1.0F};
constexpr Rgba kMeasuredZmp{0.88F, 0.12F, 0.10F, 1.0F};
constexpr Rgba kSupportSole{0.20F, 0.62F, 0.30F, 0.45F};
constexpr double kTrail = 1.0;  // [s] of ZMP history drawn as dots
constexpr float kFootAlpha = 0.3F;

FloorMarker disc(const Eigen::Vector2d& at, double radius, Rgba rgba, double lift) {
  FloorMarker m;
  m.position = at;
  m.half_size = Eigen::Vector2d(radius, radius);
  m.rgba = rgba;
  m.lift = lift;
  return m;
}

// The markers of sample k: support soles, then the trails (every frame's position), then the
// current discs on top.
void markers_at(const DriveResult& drive, const SoleGeometry& sole, const std::vector<std::size_t>& frames,
                std::size_t frame, std::vector<FloorMarker>& out) {
  out.clear();
  const DriveSample& now = drive.samples[frames[frame]];
  for (StepFoot foot : {StepFoot::Left, StepFoot::Right}) {
    if (now.planned.phase == SupportPhase::Single && now.planned.support != foot) continue;
    FloorMarker m;
    m.shape = FloorMarker::Shape::Box;
    m.position = now.planned.feet.of(foot).head<2>();
    m.half_size = Eigen::Vector2d(0.5 * sole.length, 0.5 * sole.width);
    m.yaw = now.planned.feet.yaw_of(foot);
    m.rgba = kSupportSole;
    m.lift = 0.0005;
    out.push_back(m);
  }
  for (std::size_t f = frame; f-- > 0;) {
    const DriveSample& s = drive.samples[frames[f]];
    if (now.planned.t - s.planned.t > kTrail) break;
    out.push_back(disc(s.planned.zmp, 0.004, kPlannedZmp, 0.002));
    if (s.zmp_defined) out.push_back(disc(s.zmp, 0.004, kMeasuredZmp, 0.0025));
  }
  out.push_back(disc(now.planned.zmp, 0.014, kPlannedZmp, 0.003));
  if (now.zmp_defined) out.push_back(disc(now.zmp, 0.010, kMeasuredZmp, 0.0035));
}

struct FootAlpha {  // see-through feet for the video's duration
  FootAlpha(RobotRenderer& r, const RobotModel& m) : renderer(r), model(m) { set(kFootAlpha); }
  ~FootAlpha() { set(1.0F); }
  FootAlpha(const FootAlpha&) = delete;
  FootAlpha& operator=(const FootAlpha&) = delete;
  void set(float alpha) {  // the foot and the link above it (the ankle) hide the sole's markers
    for (StepFoot foot : {StepFoot::Left, StepFoot::Right}) {
      renderer.set_body_alpha(model.foot_body(foot), alpha);
      renderer.set_body_alpha(model.mj()->body_parentid[model.foot_body(foot)], alpha);
    }
  }
  RobotRenderer& renderer;
  const RobotModel& model;
};

}  // namespace

VideoReport write_drive_video(RobotRenderer& renderer, const RobotModel& model, const DriveResult& drive,
                              const std::filesystem::path& file, int fps, std::optional<std::filesystem::path> ffmpeg) {
  if (fps < 1 || fps > 120) throw std::invalid_argument(fmt::format("video: {} frames per second (1 to 120)", fps));
  if (drive.samples.empty()) throw std::invalid_argument("video: a drive without samples");
  const auto start = std::chrono::steady_clock::now();
  const PostureSeries postures = postures_of(model, drive);
  const std::vector<std::size_t> frames = samples_every(postures.t, 1.0 / fps);
  const RenderSize size = renderer.size();
  std::unique_ptr<VideoSink> sink = open_video(file, size.width, size.height, fps, std::move(ffmpeg));
  FootAlpha see_through(renderer, model);
  std::vector<FloorMarker> markers;
  CameraView camera;
  camera.azimuth = 120.0;
  camera.elevation = -35.0;  // steep enough to see the floor between the feet
  camera.distance = 1.2;
  for (std::size_t f = 0; f < frames.size(); ++f) {
    const DriveSample& s = drive.samples[frames[f]];
    camera.lookat = Eigen::Vector3d(s.base_position.x(), s.base_position.y(), 0.18);
    markers_at(drive, model.sole_geometry(), frames, f, markers);
    const std::string label = fmt::format("t = {:.2f} s   ZMP: planned (blue), measured (red)", s.planned.t);
    sink->add(renderer.render(postures.qpos.col(static_cast<Eigen::Index>(frames[f])), camera, markers, label));
  }
  sink->finish();
  return {sink->path(), static_cast<int>(frames.size()),
          std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count()};
}

}  // namespace pedilab

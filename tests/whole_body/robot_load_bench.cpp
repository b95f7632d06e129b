// What loading a robot costs (RobotModel::load: robot.yaml, the model, MuJoCo's compilation):
//   RobotLoad/mjcf              the shipped MJCF of UT-mu2
//   RobotLoad/urdf              its URDF (converted to MJCF in memory)
//   RobotLoad/urdf-published    the test robot "as published" (tests/data/published-urdf): five
//                               tiny collision meshes, four dropped ones, visuals (not loaded)
//   RobotLoad/urdf-meshes-20k   the shipped URDF with a collision mesh of 20 000 triangles (a UV
//                               sphere, binary STL, each of its own scale) beside each of its box
//                               groups (the feet's replaced by the soles): what a published robot's
//                               STL collision meshes cost (MuJoCo computes each one's convex hull)
#include <benchmark/benchmark.h>

#include <unistd.h>

#include <cmath>
#include <cstdint>
#include <array>
#include <filesystem>
#include <fstream>
#include <numbers>
#include <iterator>
#include <string>
#include <vector>

#include "core/robot/robot_model.hpp"
#include "tests/support/published_robot.hpp"

namespace pedilab {
namespace {

namespace fs = std::filesystem;

fs::path shipped() { return fs::path(PEDILAB_SOURCE_DIR) / "models" / "ut-mu2"; }

// A unit-diameter UV sphere of 2 x columns x rows triangles as binary STL.
std::string sphere_stl(int columns, int rows) {
  std::string out(80, '\0');
  const std::uint32_t n = static_cast<std::uint32_t>(2 * columns * rows);
  out.append(reinterpret_cast<const char*>(&n), 4);
  const auto point = [&](int i, int j) {
    const double theta = std::numbers::pi * j / rows, phi = 2.0 * std::numbers::pi * i / columns;
    return std::array<float, 3>{static_cast<float>(0.5 * std::sin(theta) * std::cos(phi)),
                                static_cast<float>(0.5 * std::sin(theta) * std::sin(phi)),
                                static_cast<float>(0.5 * std::cos(theta))};
  };
  const auto triangle = [&](const std::array<float, 3>& a, const std::array<float, 3>& b, const std::array<float, 3>& c) {
    const float normal[3] = {0.0F, 0.0F, 0.0F};
    out.append(reinterpret_cast<const char*>(normal), 12);
    for (const auto* v : {&a, &b, &c}) out.append(reinterpret_cast<const char*>(v->data()), 12);
    out.append(2, '\0');
  };
  for (int i = 0; i < columns; ++i) {
    for (int j = 0; j < rows; ++j) {
      triangle(point(i, j), point(i + 1, j), point(i + 1, j + 1));
      triangle(point(i, j), point(i + 1, j + 1), point(i, j + 1));
    }
  }
  return out;
}

// The shipped URDF with a sphere mesh inside each link's collision boxes, each of its own scale
// (so each is a mesh asset of its own, as a robot's meshes are); made once, removed at exit.
class HeavyRobot {
 public:
  HeavyRobot() : dir_(fs::temp_directory_path() / ("pedilab-load-bench-" + std::to_string(::getpid()))) {
    fs::create_directories(dir_);
    std::ofstream(dir_ / "sphere.stl", std::ios::binary) << sphere_stl(200, 50);
    std::ifstream in(shipped() / "ut-mu2.urdf");
    std::string urdf((std::istreambuf_iterator<char>(in)), {});
    const std::string end = "</collision>\n  </link>";
    int k = 0;
    for (std::size_t at = urdf.find(end); at != std::string::npos; at = urdf.find(end, at + end.size())) {
      const std::string mesh = "</collision>\n    <collision><geometry><mesh filename=\"sphere.stl\" scale=\"" +
                               std::to_string(0.02 + 0.0001 * ++k) + " 0.02 0.02\"/></geometry></collision>";
      urdf.replace(at, std::string("</collision>").size(), mesh);
      at += mesh.size() - std::string("</collision>").size();
    }
    std::ofstream(dir_ / "robot.urdf") << urdf;
    std::ofstream(dir_ / "robot.yaml") << "extends: " << (shipped() / "robot.yaml").string() << "\nmodel: robot.urdf\n";
  }
  ~HeavyRobot() { fs::remove_all(dir_); }
  HeavyRobot(const HeavyRobot&) = delete;
  HeavyRobot& operator=(const HeavyRobot&) = delete;
  fs::path yaml() const { return dir_ / "robot.yaml"; }

 private:
  fs::path dir_;
};

fs::path shipped_mjcf() { return shipped() / "robot.yaml"; }
fs::path shipped_urdf() { return shipped() / "robot-urdf.yaml"; }
fs::path heavy_robot() {
  static const HeavyRobot robot;
  return robot.yaml();
}

void load(benchmark::State& state, fs::path (*yaml)(), std::vector<fs::path> packages) {
  const fs::path file = yaml();
  int meshes = 0;
  for (auto _ : state) {
    const auto model = RobotModel::load(file, packages);
    meshes = model->mj()->nmesh;
    benchmark::DoNotOptimize(model->mj());
  }
  state.counters["meshes"] = meshes;
}

BENCHMARK_CAPTURE(load, mjcf, &shipped_mjcf, {})->Name("RobotLoad/mjcf")->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(load, urdf, &shipped_urdf, {})->Name("RobotLoad/urdf")->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(load, published, &test::published_robot_yaml, {test::published_package_path()})
    ->Name("RobotLoad/urdf-published")
    ->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(load, heavy, &heavy_robot, {})->Name("RobotLoad/urdf-meshes-20k")->Unit(benchmark::kMillisecond);

}  // namespace
}  // namespace pedilab

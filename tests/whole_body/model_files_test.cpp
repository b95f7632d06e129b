// The files an MJCF reads (core/robot/model_files.hpp), for the journal's fingerprint: nested
// includes, meshes, textures and height fields under the compiler's folders, strippath. Each file
// listed is one MuJoCo itself reads: moved away, the model no longer loads.
#include <gtest/gtest.h>

#include <unistd.h>

#include <cstdint>
#include <filesystem>
#include <fstream>
#include <memory>
#include <string>
#include <vector>

#include <mujoco/mujoco.h>

#include "core/robot/model_files.hpp"
#include "core/robot/robot_model.hpp"
#include "tests/support/published_robot.hpp"

namespace pedilab {
namespace {

namespace fs = std::filesystem;

// A 1 x 1 RGB PNG.
constexpr char kPng[] =
    "\x89\x50\x4e\x47\x0d\x0a\x1a\x0a\x00\x00\x00\x0d\x49\x48\x44\x52\x00\x00\x00\x01\x00\x00\x00\x01\x08\x02\x00\x00"
    "\x00\x90\x77\x53\xde\x00\x00\x00\x0c\x49\x44\x41\x54\x78\x9c\x63\xf8\xcf\xc0\x00\x00\x03\x01\x01\x00\xc9\xfe\x92"
    "\xef\x00\x00\x00\x00\x49\x45\x4e\x44\xae\x42\x60\x82";

class ModelFiles : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() / ("pedilab-model-files-" + std::to_string(::getpid()));
    fs::remove_all(dir_);
    write("robot/main.xml", R"(<mujoco>
  <compiler meshdir="assets/meshes" texturedir="assets/textures"/>
  <include file="parts/assets.xml"/>
  <worldbody>
    <geom type="plane" size="1 1 0.1" material="checker"/>
    <include file="parts/body.xml"/>
  </worldbody>
</mujoco>
)");
    write("robot/parts/assets.xml", R"(<mujoco><asset>
  <mesh name="cube" file="cube.stl"/>
  <texture name="dot" type="2d" file="dot.png"/>
  <material name="checker" texture="dot"/>
  <hfield name="ground" file="ground.bin" size="1 1 0.1 0.1"/>
</asset></mujoco>
)");
    // Nested includes are relative to the main file's folder, as MuJoCo 2.2 reads them.
    write("robot/parts/body.xml", R"(<mujoco><body name="b" pos="0 0 1"><freejoint/><geom type="mesh" mesh="cube"/>
  <include file="parts/inner.xml"/></body></mujoco>
)");
    write("robot/parts/inner.xml", "<mujoco><geom type=\"sphere\" size=\"0.05\"/></mujoco>\n");
    fs::create_directories(dir_ / "robot/assets/meshes");
    fs::copy_file(test::published_package_path() / "ut_mu2_description/meshes/box.stl", dir_ / "robot/assets/meshes/cube.stl");
    write("robot/assets/textures/dot.png", std::string(kPng, sizeof kPng - 1));
    std::string field(8 + 4 * 4, '\0');  // int32 rows, int32 columns, then rows x columns floats
    field[0] = 2;
    field[4] = 2;
    write("robot/assets/meshes/ground.bin", field);
  }
  void TearDown() override { fs::remove_all(dir_); }

  void write(const fs::path& relative, const std::string& text) const {
    fs::create_directories((dir_ / relative).parent_path());
    std::ofstream(dir_ / relative, std::ios::binary) << text;
  }

  static bool loads(const fs::path& mjcf) {
    std::unique_ptr<mjModel, decltype(&mj_deleteModel)> m(mj_loadXML(mjcf.c_str(), nullptr, nullptr, 0), mj_deleteModel);
    return m != nullptr;
  }

  fs::path dir_;
};

TEST_F(ModelFiles, AreTheFilesMujocoReads) {
  const fs::path robot = dir_ / "robot";
  const fs::path main = robot / "main.xml";
  ASSERT_TRUE(loads(main));
  const std::vector<fs::path> expected{main,
                                       robot / "parts/assets.xml",
                                       robot / "parts/body.xml",
                                       robot / "parts/inner.xml",
                                       robot / "assets/meshes/cube.stl",
                                       robot / "assets/textures/dot.png",
                                       robot / "assets/meshes/ground.bin"};
  EXPECT_EQ(mjcf_files(main), expected);
  for (std::size_t i = 1; i < expected.size(); ++i) {
    fs::rename(expected[i], dir_ / "moved");
    EXPECT_FALSE(loads(main)) << expected[i] << " moved away, and MuJoCo still loads the model";
    fs::rename(dir_ / "moved", expected[i]);
  }
  ASSERT_TRUE(loads(main));
}

TEST_F(ModelFiles, StrippathTakesTheLastPartOfEachName) {
  write("robot/strip.xml", R"(<mujoco>
  <compiler meshdir="assets/meshes" strippath="true"/>
  <asset><mesh name="cube" file="some/folder/cube.stl"/></asset>
  <worldbody><body><freejoint/><geom type="mesh" mesh="cube"/></body></worldbody>
</mujoco>
)");
  ASSERT_TRUE(loads(dir_ / "robot/strip.xml"));
  EXPECT_EQ(mjcf_files(dir_ / "robot/strip.xml"),
            (std::vector<fs::path>{dir_ / "robot/strip.xml", dir_ / "robot/assets/meshes/cube.stl"}));
}

TEST_F(ModelFiles, TheRobotModelListsThemAndAUrdfsResolvedMeshes) {
  const fs::path shipped = fs::path(PEDILAB_SOURCE_DIR) / "models" / "ut-mu2";
  const auto mjcf = RobotModel::load(shipped / "robot.yaml");
  EXPECT_EQ(std::vector<fs::path>(mjcf->model_files().begin(), mjcf->model_files().end()),
            std::vector<fs::path>{shipped / "ut-mu2.xml"});
  const auto urdf = RobotModel::load(shipped / "robot-urdf.yaml");
  EXPECT_EQ(std::vector<fs::path>(urdf->model_files().begin(), urdf->model_files().end()),
            std::vector<fs::path>{shipped / "ut-mu2.urdf"});
  const auto published = RobotModel::load(test::published_robot_yaml(), {test::published_package_path()});
  EXPECT_EQ(published->model_files().size(), 6u);  // the URDF and five mesh files (urdf_meshes_test)
}

}  // namespace
}  // namespace pedilab

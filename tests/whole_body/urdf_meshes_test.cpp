// URDFs as published: package:// names through the package path, what MuJoCo 2.2 reads of a mesh
// file (ASCII STL converted), collision meshes as MuJoCo's convex hulls with their scale and the
// others dropped with one note per link, MuJoCo's parent-child contact filter, the renderer's copy
// with the visual geometry, xacro refused. The test robot (tests/data/published-urdf) is the
// shipped URDF plus all of that: its masses, inertias and joints are the shipped robot's bit for
// bit, and at its nominal posture only the soles touch anything.
#include <gtest/gtest.h>

#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <memory>
#include <set>
#include <string>
#include <vector>

#include <Eigen/Core>
#include <fmt/format.h>

#include "core/robot/mesh_file.hpp"
#include "core/robot/package_path.hpp"
#include "core/robot/robot_model.hpp"
#include "core/robot/urdf_model.hpp"
#include "tests/support/published_robot.hpp"
#include "tests/support/scoped_env.hpp"

namespace pedilab {
namespace {

namespace fs = std::filesystem;

using MjModelPtr = std::unique_ptr<mjModel, decltype(&mj_deleteModel)>;

class TempFolder : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() / ("pedilab-urdf-meshes-" + std::to_string(::getpid()));
    fs::remove_all(dir_);
    fs::create_directories(dir_);
  }
  void TearDown() override { fs::remove_all(dir_); }

  fs::path write(const fs::path& relative, const std::string& text) const {
    const fs::path file = dir_ / relative;
    fs::create_directories(file.parent_path());
    std::ofstream(file, std::ios::binary) << text;
    return file;
  }

  fs::path dir_;
};

std::string mesh_dir() { return (test::published_package_path() / "ut_mu2_description" / "meshes").string(); }

// --- package path ------------------------------------------------------------------------------

using PackagePath = TempFolder;

TEST_F(PackagePath, PackagesAreFoldersOfTheSearchPathTheFirstOneWinning) {
  write("a/p1/x.stl", "x");
  write("b/p1/y.stl", "y");
  write("b/p2/z.stl", "z");
  write("p3/w.stl", "w");
  const std::vector<fs::path> search{dir_ / "a", dir_ / "b", dir_ / "p3"};
  EXPECT_EQ(resolve_model_file("package://p1/x.stl", "/", search).file, dir_ / "a/p1/x.stl");
  EXPECT_EQ(resolve_model_file("package://p2/z.stl", "/", search).file, dir_ / "b/p2/z.stl");
  EXPECT_EQ(resolve_model_file("package://p3/w.stl", "/", search).file, dir_ / "p3/w.stl") << "a search folder named so";
  // The first folder holding the package is the package, as in ROS: b/p1/y.stl is not found.
  const ResolvedFile shadowed = resolve_model_file("package://p1/y.stl", "/", search);
  EXPECT_EQ(shadowed.problem, "file not found: " + (dir_ / "a/p1/y.stl").string());
  const ResolvedFile absent = resolve_model_file("package://p4/v.stl", "/", search);
  EXPECT_EQ(absent.problem, fmt::format("package 'p4' not found in the package path ({}:{}:{})", (dir_ / "a").string(),
                                        (dir_ / "b").string(), (dir_ / "p3").string()));
  EXPECT_NE(resolve_model_file("package://p1/x.stl", "/", {}).problem.find("no package path (--package-path DIR or "
                                                                           "PEDILAB_PACKAGE_PATH)"),
            std::string::npos);
  EXPECT_NE(resolve_model_file("package://p1", "/", search).problem.find("package://NAME/PATH"), std::string::npos);
}

TEST_F(PackagePath, FileUrisAndPathsResolveAgainstTheUrdfsFolder) {
  const fs::path file = write("robot/meshes/m.stl", "m");
  const fs::path base = dir_ / "robot";
  EXPECT_EQ(resolve_model_file("meshes/m.stl", base, {}).file, file);
  EXPECT_EQ(resolve_model_file("./meshes/../meshes/m.stl", base, {}).file, file);
  EXPECT_EQ(resolve_model_file("file://meshes/m.stl", base, {}).file, file);
  EXPECT_EQ(resolve_model_file("file://" + file.string(), "/elsewhere", {}).file, file);
  EXPECT_EQ(resolve_model_file(file.string(), "/elsewhere", {}).problem, "");
  EXPECT_EQ(resolve_model_file("meshes", base, {}).problem, "not a regular file: " + (base / "meshes").string());
  EXPECT_EQ(resolve_model_file("http://example.com/m.stl", base, {}).problem, "unsupported URI scheme 'http://'");
}

TEST_F(PackagePath, TheEnvironmentVariableFollowsTheGivenFolders) {
  const test::ScopedEnv variable("PEDILAB_PACKAGE_PATH", "/b::/a:");
  EXPECT_EQ(package_search_path({"/c"}), (std::vector<fs::path>{"/c", "/b", "/a"}));
}

// --- mesh files ----------------------------------------------------------------------------------

using MeshFile = TempFolder;

TEST_F(MeshFile, MujocosFormatsPassAsciiStlBecomesBinaryTheRestIsRefused) {
  EXPECT_EQ(mesh_format_problem("a/b.STL"), "");
  EXPECT_EQ(mesh_format_problem("a/b.obj"), "");
  EXPECT_EQ(mesh_format_problem("b.msh"), "");
  EXPECT_EQ(mesh_format_problem("package://p/b.dae"), "unsupported format .dae (MuJoCo 2.2 reads STL, OBJ and MSH)");
  EXPECT_NE(mesh_format_problem("b"), "");

  const MeshBytes binary = read_mesh_file(mesh_dir() + "/box.stl");
  const MeshBytes ascii = read_mesh_file(mesh_dir() + "/box_ascii.stl");
  ASSERT_EQ(binary.problem, "");
  ASSERT_EQ(ascii.problem, "");
  EXPECT_EQ(ascii.extension, ".stl");
  // The same 12 triangles as the binary file the generator wrote (headers aside).
  ASSERT_EQ(ascii.data.size(), 84u + 12u * 50u);
  EXPECT_EQ(ascii.data.substr(80), binary.data.substr(80));

  EXPECT_NE(read_mesh_file(write("truncated.stl", binary.data.substr(0, 200))).problem.find("not an STL file"),
            std::string::npos);
  EXPECT_NE(read_mesh_file(write("broken.stl", "solid x\nfacet normal 0 0 1\nouter loop\nvertex 0 0\nendsolid\n")).problem,
            "");
  EXPECT_NE(read_mesh_file(write("two.stl", "solid x\nvertex 0 0 0\nvertex 1 0 0\nendsolid\n")).problem.find(
                "without three vertices"),
            std::string::npos);
  EXPECT_NE(read_mesh_file(write("empty.obj", "")).problem.find("empty file"), std::string::npos);
}

// --- the published robot -------------------------------------------------------------------------

std::string body_name(const mjModel* m, int geom) { return mj_id2name(m, mjOBJ_BODY, m->geom_bodyid[geom]); }

TEST(PublishedUrdf, CollisionMeshesAreConvexHullsAndTheRestIsTheShippedRobot) {
  const auto published = RobotModel::load(test::published_robot_yaml(), {test::published_package_path()});
  const auto shipped = RobotModel::load(std::string(PEDILAB_SOURCE_DIR) + "/models/ut-mu2/robot-urdf.yaml");
  const mjModel* a = shipped->mj();
  const mjModel* b = published->mj();
  ASSERT_EQ(a->nbody, b->nbody);
  ASSERT_EQ(a->njnt, b->njnt);
  ASSERT_EQ(a->nu, b->nu);
  // Inertias are the URDF's <inertial>s, never the meshes' (inertiafromgeom="false"): bit for bit.
  for (int i = 0; i < a->nbody; ++i) {
    EXPECT_EQ(a->body_mass[i], b->body_mass[i]) << mj_id2name(a, mjOBJ_BODY, i);
    for (int k = 0; k < 3; ++k) {
      EXPECT_EQ(a->body_inertia[3 * i + k], b->body_inertia[3 * i + k]);
      EXPECT_EQ(a->body_ipos[3 * i + k], b->body_ipos[3 * i + k]);
      EXPECT_EQ(a->body_pos[3 * i + k], b->body_pos[3 * i + k]);
    }
  }
  for (int q = 0; q < a->nq; ++q) EXPECT_EQ(a->qpos0[q], b->qpos0[q]);

  // One mesh geom on each link that has a resolving collision mesh: its convex hull computed,
  // colliding as the boxes do, its scale honoured (a unit cube scaled to 0.8 of the link's box:
  // the bounding sphere is half the scaled diagonal).
  ASSERT_EQ(b->ngeom, a->ngeom + static_cast<int>(test::published_links_with_meshes().size()));
  std::set<std::string> links;
  for (int g = 0; g < b->ngeom; ++g) {
    if (b->geom_type[g] != mjGEOM_MESH) continue;
    const std::string link = body_name(b, g);
    links.insert(link);
    EXPECT_GE(b->mesh_graphadr[b->geom_dataid[g]], 0) << link << ": no convex hull";
    EXPECT_EQ(b->geom_contype[g], 1);
    EXPECT_EQ(b->geom_conaffinity[g], 1);
    if (link.ends_with("hip_abduction") || link == "right_knee_flexion" || link == "left_shoulder_abduction") {
      const Eigen::Vector3d box = link.ends_with("hip_abduction") ? Eigen::Vector3d(0.061, 0.14, 0.068)
                                  : link == "right_knee_flexion"  ? Eigen::Vector3d(0.077, 0.173, 0.0714)
                                                                  : Eigen::Vector3d(0.0415, 0.118, 0.047);
      EXPECT_NEAR(b->geom_rbound[g], 0.5 * 0.8 * box.norm(), 1e-6) << link;
    }
  }
  EXPECT_EQ(links, test::published_links_with_meshes());

  // One note per link with dropped meshes, naming it and each mesh's reason.
  const auto notes = published->notes();
  ASSERT_EQ(notes.size(), test::published_links_with_dropped_meshes().size());
  std::set<std::string> noted;
  for (const std::string& note : notes) {
    EXPECT_EQ(note.rfind(test::published_robot_urdf().string() + ": link '", 0), 0u) << note;
    const std::size_t start = note.find("link '") + 6;
    noted.insert(note.substr(start, note.find('\'', start) - start));
  }
  EXPECT_EQ(noted, test::published_links_with_dropped_meshes());
  const auto note_of = [&](const std::string& link) {
    for (const std::string& note : notes) {
      if (note.find("link '" + link + "'") != std::string::npos) return note;
    }
    return std::string();
  };
  EXPECT_NE(note_of("left_elbow_flexion").find("forearm.dae' dropped: unsupported format .dae"), std::string::npos);
  EXPECT_NE(note_of("right_elbow_flexion").find("absent_forearm.stl' dropped: file not found: " + mesh_dir()),
            std::string::npos);
  EXPECT_NE(note_of("right_shoulder_abduction").find("package 'ut_mu2_meshes' not found in the package path"),
            std::string::npos);
  EXPECT_NE(note_of("left_hand").find("hand.dae' dropped: unsupported format .dae (MuJoCo 2.2 reads STL, OBJ and "
                                      "MSH); collision mesh 'package://ut_mu2_description/meshes/absent_hand.stl' "
                                      "dropped: file not found"),
            std::string::npos)
      << note_of("left_hand");

  // The files it was read from: the URDF and every mesh that resolved, the visual head too.
  const auto files = published->model_files();
  const std::vector<fs::path> expected{test::published_robot_urdf(),
                                       mesh_dir() + "/box.stl",
                                       mesh_dir() + "/head.obj",
                                       test::published_robot_folder() / "meshes" / "arm.stl",
                                       mesh_dir() + "/wedge.obj",
                                       mesh_dir() + "/box_ascii.stl"};
  EXPECT_EQ(std::set<fs::path>(files.begin(), files.end()), std::set<fs::path>(expected.begin(), expected.end()));

  // Standing at the nominal posture, sole bottoms on the floor: only the soles touch anything.
  std::unique_ptr<mjData, decltype(&mj_deleteData)> d(mj_makeData(b), mj_deleteData);
  Eigen::Map<Eigen::VectorXd>(d->qpos, b->nq) = published->nominal_configuration();
  mj_kinematics(b, d.get());
  double lowest = INFINITY;
  for (StepFoot f : {StepFoot::Left, StepFoot::Right}) {
    const int body = published->foot_body(f);
    lowest = std::min(lowest, (Eigen::Map<const Eigen::Matrix<double, 3, 3, Eigen::RowMajor>>(d->xmat + 9 * body) *
                                   published->sole_centre_in_foot(f) +
                               Eigen::Map<const Eigen::Vector3d>(d->xpos + 3 * body))
                                  .z());
  }
  d->qpos[published->base_qpos() + 2] -= lowest + 1e-4;  // 0.1 mm into the floor
  mj_forward(b, d.get());
  EXPECT_GE(d->ncon, 2);
  for (int c = 0; c < d->ncon; ++c) {
    const mjContact& contact = d->contact[c];
    const std::string pair = body_name(b, contact.geom1) + " / " + body_name(b, contact.geom2);
    EXPECT_TRUE(pair == "world / left_foot" || pair == "world / right_foot") << pair;
  }
}

TEST(PublishedUrdf, WithoutAPackagePathItsPackageMeshesAreDroppedAndTheVariableIsAPackagePath) {
  const auto bare = [] {
    const test::ScopedEnv unset("PEDILAB_PACKAGE_PATH", nullptr);
    return RobotModel::load(test::published_robot_yaml());
  }();
  const auto from_variable = [] {
    const test::ScopedEnv variable("PEDILAB_PACKAGE_PATH", ("/nonexistent:" + test::published_package_path().string()).c_str());
    return RobotModel::load(test::published_robot_yaml());
  }();
  const auto from_flag = RobotModel::load(test::published_robot_yaml(), {test::published_package_path()});

  // Only the plain relative name resolves: left_shoulder_abduction's mesh; 8 links noted.
  int meshes = 0;
  for (int g = 0; g < bare->mj()->ngeom; ++g) meshes += bare->mj()->geom_type[g] == mjGEOM_MESH;
  EXPECT_EQ(meshes, 1);
  EXPECT_EQ(bare->notes().size(), 8u);
  for (const std::string& note : bare->notes()) {
    EXPECT_TRUE(note.find("no package path") != std::string::npos || note.find("unsupported format .dae") != std::string::npos)
        << note;
  }
  EXPECT_EQ(from_variable->mj()->ngeom, from_flag->mj()->ngeom);
  EXPECT_EQ(from_variable->notes().size(), from_flag->notes().size());
}

// --- conversion details on a small robot ---------------------------------------------------------

class UrdfMeshes : public TempFolder {
 protected:
  void SetUp() override {
    TempFolder::SetUp();
    settings_.file = dir_ / "robot.yaml";
    settings_.model = dir_ / "arm.urdf";
    settings_.trunk = "base";
    settings_.left = {"left_foot", {{-0.04, 0.06}, {-0.03, 0.03}, -0.01}};
    settings_.right = {"right_foot", {{-0.04, 0.06}, {-0.03, 0.03}, -0.01}};
    settings_.rated_torque = 2.0;
    fs::copy_file(mesh_dir() + "/box.stl", dir_ / "cube.stl");
  }

  // A trunk with two feet and an arm of two links hanging beside it; `upper`, `lower`: the arm
  // links' collision geometry.
  std::string arm_robot(const std::string& upper, const std::string& lower, const std::string& extra = "") const {
    const std::string inertial =
        "<inertial><mass value=\"0.5\"/><inertia ixx=\"0.001\" ixy=\"0\" ixz=\"0\" iyy=\"0.001\" iyz=\"0\" izz=\"0.001\"/></inertial>";
    const auto link = [&](const std::string& name, const std::string& geometry) {
      return "<link name=\"" + name + "\">" + inertial + geometry + "</link>\n";
    };
    const auto joint = [](const std::string& name, const std::string& parent, const std::string& child,
                          const std::string& xyz) {
      return "<joint name=\"" + name + "\" type=\"revolute\"><parent link=\"" + parent + "\"/><child link=\"" + child +
             "\"/><origin xyz=\"" + xyz + "\"/><axis xyz=\"0 1 0\"/><limit lower=\"-1\" upper=\"1\" effort=\"3\" "
             "velocity=\"1\"/></joint>\n";
    };
    return "<robot name=\"arm\">\n" +
           link("base", "<collision><geometry><box size=\"0.2 0.2 0.2\"/></geometry></collision>") +
           joint("left_hip", "base", "left_foot", "0 0.05 -0.3") + link("left_foot", "") +
           joint("right_hip", "base", "right_foot", "0 -0.05 -0.3") + link("right_foot", "") +
           joint("shoulder", "base", "upper", "0 0.12 0") + link("upper", upper) + joint("elbow", "upper", "lower", "0 0 0") +
           link("lower", lower) + extra + "</robot>\n";
  }

  MjModelPtr load(const std::string& urdf, UrdfConversionOptions& options, ConvertedUrdf* converted = nullptr) const {
    std::ofstream(settings_.model) << urdf;
    return MjModelPtr(load_urdf_model(settings_, options, converted), mj_deleteModel);
  }

  // The pairs of bodies in contact at the model's qpos0.
  static std::set<std::string> contacts(const mjModel* m) {
    std::unique_ptr<mjData, decltype(&mj_deleteData)> d(mj_makeData(m), mj_deleteData);
    d->qpos[2] += 1.0;  // off the floor
    mj_forward(m, d.get());
    std::set<std::string> pairs;
    for (int c = 0; c < d->ncon; ++c) pairs.insert(body_name(m, d->contact[c].geom1) + "/" + body_name(m, d->contact[c].geom2));
    return pairs;
  }

  RobotSettings settings_;
};

// MuJoCo (filterparent, on by default) skips contacts between a body and its parent; a mesh
// overlapping its grandparent collides.
TEST_F(UrdfMeshes, MujocoFiltersParentChildContactsOnly) {
  const std::string cube = "<collision><geometry><mesh filename=\"cube.stl\" scale=\"0.1 0.1 0.1\"/></geometry></collision>";
  const std::string far = "<collision><origin xyz=\"0 0.3 0\"/><geometry><mesh filename=\"cube.stl\" scale=\"0.1 0.1 0.1\"/></geometry></collision>";
  UrdfConversionOptions options;
  // The upper arm overlaps the trunk (its parent), the lower arm is away from both.
  EXPECT_EQ(contacts(load(arm_robot(cube, far), options).get()), std::set<std::string>{});
  // The lower arm overlaps the trunk (its grandparent) and the upper arm (its parent).
  EXPECT_EQ(contacts(load(arm_robot(cube, cube), options).get()), std::set<std::string>{"base/lower"});
}

TEST_F(UrdfMeshes, AMeshMujocoRefusesIsDroppedWithItsReason) {
  write("broken.obj", "garbage\n");
  const std::string broken = "<collision><geometry><mesh filename=\"broken.obj\"/></geometry></collision>";
  const std::string cube = "<collision><geometry><mesh filename=\"cube.stl\" scale=\"0.05 0.05 0.05\"/></geometry></collision>";
  UrdfConversionOptions options;
  ConvertedUrdf converted;
  const MjModelPtr model = load(arm_robot(cube, broken), options, &converted);
  ASSERT_NE(model, nullptr);
  EXPECT_EQ(model->nmesh, 1);
  ASSERT_EQ(converted.notes.size(), 1u);
  EXPECT_EQ(converted.notes[0], settings_.model.string() + ": link 'lower': collision mesh 'broken.obj' dropped: MuJoCo "
                                                           "refused it: no vertices");
  EXPECT_EQ(options.refused.count(dir_ / "broken.obj"), 1u);
}

TEST_F(UrdfMeshes, TheRenderCopyDrawsTheVisualsAndHidesThatLinksCollisionGeometry) {
  const std::string cube = "<collision><geometry><mesh filename=\"cube.stl\" scale=\"0.05 0.05 0.05\"/></geometry></collision>";
  const std::string visuals =
      "<visual><geometry><mesh filename=\"cube.stl\" scale=\"0.02 0.02 0.3\"/></geometry>"
      "<material name=\"green\"><color rgba=\"0 1 0 1\"/></material></visual>"
      "<visual><geometry><mesh filename=\"absent.stl\"/></geometry></visual>"
      "<visual><geometry><mesh filename=\"package://none/visual.dae\"/></geometry></visual>";
  const std::string urdf = arm_robot(cube + visuals, cube);
  UrdfConversionOptions physics_options;
  const MjModelPtr physics = load(urdf, physics_options);
  UrdfConversionOptions render_options;
  render_options.visuals = true;
  ConvertedUrdf converted;
  const MjModelPtr render = load(urdf, render_options, &converted);
  EXPECT_NE(converted.mjcf.find("inertiafromgeom=\"false\""), std::string::npos);
  EXPECT_TRUE(converted.notes.empty()) << "a visual that does not resolve is not drawn, without a note";
  ASSERT_EQ(render->ngeom, physics->ngeom + 1);
  for (int b = 0; b < physics->nbody; ++b) {
    EXPECT_EQ(render->body_mass[b], physics->body_mass[b]);
    for (int k = 0; k < 3; ++k) EXPECT_EQ(render->body_inertia[3 * b + k], physics->body_inertia[3 * b + k]);
  }
  int visual = 0;
  for (int g = 0; g < render->ngeom; ++g) {
    const std::string link = body_name(render.get(), g);
    if (render->geom_contype[g] == 0) {
      ++visual;
      EXPECT_EQ(link, "upper");
      EXPECT_EQ(render->geom_conaffinity[g], 0);
      EXPECT_EQ(render->geom_group[g], 1);
      ASSERT_GE(render->geom_matid[g], 0);
      EXPECT_EQ(render->mat_rgba[4 * render->geom_matid[g] + 1], 1.0F);
    } else {
      EXPECT_EQ(render->geom_group[g], link == "upper" ? 3 : 0) << link;
    }
  }
  EXPECT_EQ(visual, 1);
}

TEST_F(UrdfMeshes, XacroIsRefusedRunXacroFirst) {
  UrdfConversionOptions options;
  settings_.model = write("arm.urdf.xacro", arm_robot("", ""));
  try {
    load_urdf_model(settings_, options);
    ADD_FAILURE() << "accepted";
  } catch (const ConfigError& e) {
    EXPECT_NE(std::string(e.what()).find(settings_.model.string() + " is a xacro file: run xacro first"), std::string::npos)
        << e.what();
  }
  settings_.model = dir_ / "arm.urdf";
  std::string urdf = arm_robot("", "", "<xacro:property name=\"width\" value=\"0.2\"/>\n");
  urdf.replace(urdf.find("<robot name=\"arm\">"), 18, "<robot name=\"arm\" xmlns:xacro=\"http://www.ros.org/wiki/xacro\">");
  try {
    load(urdf, options);
    ADD_FAILURE() << "accepted";
  } catch (const ConfigError& e) {
    EXPECT_NE(std::string(e.what()).find(settings_.model.string() + " uses xacro"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("run xacro first"), std::string::npos) << e.what();
  }
}

// <transmission>, <gazebo> and <material> change nothing: the same MJCF text without them.
TEST_F(UrdfMeshes, TransmissionGazeboAndMaterialTagsAreIgnored) {
  const std::string plain = arm_robot("", "");
  std::string tagged = arm_robot(
      "", "<visual><geometry><box size=\"0.1 0.1 0.1\"/></geometry><material name=\"undefined\"/></visual>",
      "<transmission name=\"t\"><type>transmission_interface/SimpleTransmission</type><joint name=\"elbow\">"
      "<hardwareInterface>EffortJointInterface</hardwareInterface></joint></transmission>\n"
      "<gazebo reference=\"lower\"><material>Gazebo/Grey</material></gazebo>\n");
  tagged.replace(tagged.find("<link"), 0, "<material name=\"grey\"><color rgba=\"0.5 0.5 0.5 1\"/></material>\n");
  std::ofstream(settings_.model) << plain;
  const std::string from_plain = mjcf_from_urdf(settings_);
  std::ofstream(settings_.model) << tagged;
  EXPECT_EQ(mjcf_from_urdf(settings_), from_plain);
}

}  // namespace
}  // namespace pedilab

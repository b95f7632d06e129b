// The URDF route of robot.yaml: the shipped URDF of UT-mu2 gives the same MuJoCo model as its MJCF
// (masses, full inertias, joint axes and limits, motors, body poses at the nominal posture), and the
// conversion rotates an <inertial> given with rpy into the link frame, adds the free joint, the
// floor, robot.yaml's soles and effort-limited motors, and writes nothing to disk.
#include <gtest/gtest.h>

#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <memory>
#include <set>
#include <string>
#include <utility>
#include <vector>

#include <Eigen/Geometry>
#include <fmt/format.h>

#include "core/robot/robot_model.hpp"
#include "core/robot/urdf_model.hpp"
#include "tests/support/shipped_robot.hpp"

namespace pedilab {
namespace {

namespace fs = std::filesystem;

std::string urdf_robot_yaml() { return std::string(PEDILAB_SOURCE_DIR) + "/models/ut-mu2/robot-urdf.yaml"; }

// Full inertia tensor about the COM in the body frame, from MuJoCo's principal axes.
Eigen::Matrix3d body_inertia(const mjModel* m, int b) {
  const Eigen::Quaterniond q(m->body_iquat[4 * b], m->body_iquat[4 * b + 1], m->body_iquat[4 * b + 2],
                             m->body_iquat[4 * b + 3]);
  const Eigen::Matrix3d r = q.normalized().toRotationMatrix();
  return r * Eigen::Vector3d(m->body_inertia + 3 * b).asDiagonal() * r.transpose();
}

// Records the largest relative difference |a - b| / max(|a|, |b|, floor) it has seen.
struct Difference {
  double floor;  // the magnitude below which a difference counts as absolute
  double largest = 0.0;
  void add(double a, double b) { largest = std::max(largest, std::abs(a - b) / std::max({std::abs(a), std::abs(b), floor})); }
  template <typename A, typename B>
  void add_all(const A& a, const B& b) {
    for (int i = 0; i < a.size(); ++i) add(a(i), b(i));
  }
};

using Vec3 = Eigen::Map<const Eigen::Vector3d>;
using Mat3 = Eigen::Map<const Eigen::Matrix<double, 3, 3, Eigen::RowMajor>>;

TEST(UrdfModel, ShippedUrdfGivesTheMjcfsModel) {
  const auto mjcf = test::shipped_robot();
  const auto urdf = RobotModel::load(urdf_robot_yaml());
  const mjModel* a = mjcf->mj();
  const mjModel* b = urdf->mj();
  ASSERT_EQ(a->nbody, b->nbody);
  ASSERT_EQ(a->njnt, b->njnt);
  ASSERT_EQ(a->nq, b->nq);
  ASSERT_EQ(a->nv, b->nv);
  ASSERT_EQ(a->nu, b->nu);
  ASSERT_EQ(a->ngeom, b->ngeom);
  constexpr double kTolerance = 1e-9;
  Difference model{1e-12};
  for (int i = 1; i < a->nbody; ++i) {
    SCOPED_TRACE(mj_id2name(a, mjOBJ_BODY, i));
    EXPECT_STREQ(mj_id2name(a, mjOBJ_BODY, i), mj_id2name(b, mjOBJ_BODY, i));
    EXPECT_EQ(a->body_parentid[i], b->body_parentid[i]);
    EXPECT_EQ(a->body_jntnum[i], b->body_jntnum[i]);
    model.add(a->body_mass[i], b->body_mass[i]);
    model.add_all(Vec3(a->body_ipos + 3 * i), Vec3(b->body_ipos + 3 * i));
    const Eigen::Matrix3d ia = body_inertia(a, i), ib = body_inertia(b, i);
    for (int k = 0; k < 9; ++k) model.add(ia(k), ib(k));
  }
  for (int j = 0; j < a->njnt; ++j) {
    SCOPED_TRACE(mj_id2name(a, mjOBJ_JOINT, j));
    EXPECT_STREQ(mj_id2name(a, mjOBJ_JOINT, j), mj_id2name(b, mjOBJ_JOINT, j));
    EXPECT_EQ(a->jnt_type[j], b->jnt_type[j]);
    EXPECT_EQ(a->jnt_bodyid[j], b->jnt_bodyid[j]);
    EXPECT_EQ(a->jnt_limited[j], b->jnt_limited[j]);
    model.add_all(Vec3(a->jnt_axis + 3 * j), Vec3(b->jnt_axis + 3 * j));
    model.add(a->jnt_range[2 * j], b->jnt_range[2 * j]);
    model.add(a->jnt_range[2 * j + 1], b->jnt_range[2 * j + 1]);
  }
  for (int u = 0; u < a->nu; ++u) {
    EXPECT_EQ(a->actuator_trnid[2 * u], b->actuator_trnid[2 * u]);
    EXPECT_EQ(a->actuator_ctrllimited[u], b->actuator_ctrllimited[u]);
    model.add(a->actuator_ctrlrange[2 * u], b->actuator_ctrlrange[2 * u]);
    model.add(a->actuator_ctrlrange[2 * u + 1], b->actuator_ctrlrange[2 * u + 1]);
    model.add(a->actuator_gear[6 * u], b->actuator_gear[6 * u]);
  }
  // The same contact exclusions: each link and its nearest ancestor with geometry.
  const auto exclusions = [](const mjModel* m) {
    std::set<std::pair<std::string, std::string>> pairs;
    for (int e = 0; e < m->nexclude; ++e) {  // signature: (body1 + 1) << 16 + body2 + 1
      pairs.insert(std::minmax(std::string(mj_id2name(m, mjOBJ_BODY, (m->exclude_signature[e] >> 16) - 1)),
                               std::string(mj_id2name(m, mjOBJ_BODY, (m->exclude_signature[e] & 0xFFFF) - 1))));
    }
    return pairs;
  };
  EXPECT_EQ(a->nexclude, 8);
  EXPECT_EQ(exclusions(a), exclusions(b));
  model.add(mjcf->total_mass(), urdf->total_mass());
  model.add(mjcf->gravity(), urdf->gravity());
  EXPECT_LE(model.largest, kTolerance);

  // The robot model's view: joints, legs, the nominal posture (the base placed on the floor by
  // the URDF route, at the ZTK's initial pose by the MJCF).
  ASSERT_EQ(mjcf->joints().size(), urdf->joints().size());
  for (std::size_t j = 0; j < mjcf->joints().size(); ++j) EXPECT_EQ(mjcf->joints()[j].name, urdf->joints()[j].name);
  for (StepFoot f : {StepFoot::Left, StepFoot::Right}) {
    const auto a_leg = mjcf->leg_joints(f), b_leg = urdf->leg_joints(f);
    EXPECT_TRUE(std::equal(a_leg.begin(), a_leg.end(), b_leg.begin(), b_leg.end()));
  }
  Difference nominal{1.0};
  nominal.add_all(mjcf->nominal_configuration(), urdf->nominal_configuration());
  EXPECT_LE(nominal.largest, kTolerance);

  // Body frames and COMs at the nominal posture, both from the same configuration.
  std::unique_ptr<mjData, decltype(&mj_deleteData)> da(mj_makeData(a), mj_deleteData), db(mj_makeData(b), mj_deleteData);
  Eigen::Map<Eigen::VectorXd>(da->qpos, a->nq) = mjcf->nominal_configuration();
  Eigen::Map<Eigen::VectorXd>(db->qpos, b->nq) = mjcf->nominal_configuration();
  mj_kinematics(a, da.get());
  mj_kinematics(b, db.get());
  Difference poses{1.0};  // [m] and rotation entries: 1e-9 of a metre at most
  for (int i = 1; i < a->nbody; ++i) {
    poses.add_all(Vec3(da->xpos + 3 * i), Vec3(db->xpos + 3 * i));
    poses.add_all(Vec3(da->xipos + 3 * i), Vec3(db->xipos + 3 * i));
    poses.add_all(Mat3(da->xmat + 9 * i).reshaped(), Mat3(db->xmat + 9 * i).reshaped());
  }
  // The soles: the bottom face of each foot's geom, in the world.
  for (StepFoot f : {StepFoot::Left, StepFoot::Right}) {
    for (const auto& [m, d] : {std::pair{a, da.get()}, std::pair{b, db.get()}}) {
      int soles = 0;
      for (int g = 0; g < m->ngeom; ++g) soles += m->geom_bodyid[g] == mjcf->foot_body(f);
      EXPECT_EQ(soles, 1);
    }
    const auto bottom_corners = [&](const mjModel* m, const mjData* d) {
      int g = 0;
      while (m->geom_bodyid[g] != mjcf->foot_body(f)) ++g;
      Eigen::Matrix<double, 3, 4> corners;
      for (int c = 0; c < 4; ++c) {
        const Eigen::Vector3d local((c & 1 ? 1 : -1) * m->geom_size[3 * g], (c & 2 ? 1 : -1) * m->geom_size[3 * g + 1],
                                    -m->geom_size[3 * g + 2]);
        corners.col(c) = Vec3(d->geom_xpos + 3 * g) + Mat3(d->geom_xmat + 9 * g) * local;
      }
      return corners;
    };
    poses.add_all(bottom_corners(a, da.get()).reshaped(), bottom_corners(b, db.get()).reshaped());
  }
  EXPECT_LE(poses.largest, kTolerance);
  std::printf("URDF vs MJCF: largest relative difference of the model %.3g, of the nominal configuration %.3g, "
              "of body poses and sole corners at the nominal posture %.3g\n",
              model.largest, nominal.largest, poses.largest);
}

class UrdfConversion : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() / ("pedilab-urdf-" + std::to_string(::getpid()));
    fs::create_directories(dir_);
    settings_.file = dir_ / "robot.yaml";
    settings_.model = dir_ / "two-legs.urdf";
    settings_.trunk = "base";
    settings_.left = {"left_foot", {{-0.04, 0.06}, {-0.03, 0.03}, -0.01}};
    settings_.right = {"right_foot", {{-0.04, 0.06}, {-0.03, 0.03}, -0.01}};
    settings_.rated_torque = 2.0;
  }
  void TearDown() override { fs::remove_all(dir_); }

  void write(const std::string& text) const { std::ofstream(settings_.model) << text; }

  std::string error_of(const std::string& text) const {
    write(text);
    try {
      mj_deleteModel(load_urdf_model(settings_));
    } catch (const ConfigError& e) {
      return e.what();
    }
    return "(accepted)";
  }

  fs::path dir_;
  RobotSettings settings_;
};

// A trunk with an inertial frame turned by rpy, two legs (one revolute with limits, one continuous
// without), the feet carrying meshes that the soles replace.
std::string two_legs(const std::string& left_limit = "<limit lower=\"-1\" upper=\"1.5\" effort=\"3.5\" velocity=\"2\"/>") {
  return R"(<robot name="two-legs">
  <link name="base">
    <inertial>
      <origin xyz="0.01 0.02 0.03" rpy="0.3 -0.5 1.1"/>
      <mass value="2"/>
      <inertia ixx="0.02" ixy="0.001" ixz="-0.002" iyy="0.03" iyz="0.0005" izz="0.04"/>
    </inertial>
    <collision><origin xyz="0 0 0.1" rpy="0 0 0"/><geometry><box size="0.2 0.3 0.4"/></geometry></collision>
  </link>
  <joint name="left_hip" type="revolute">
    <parent link="base"/><child link="left_foot"/>
    <origin xyz="0 0.1 -0.3" rpy="0.2 0 0"/><axis xyz="0 1 0"/>
    )" + left_limit + R"(
  </joint>
  <link name="left_foot">
    <inertial><mass value="0.5"/><inertia ixx="0.001" ixy="0" ixz="0" iyy="0.001" iyz="0" izz="0.001"/></inertial>
    <collision><geometry><mesh filename="foot.stl"/></geometry></collision>
  </link>
  <joint name="right_hip" type="continuous">
    <parent link="base"/><child link="right_foot"/>
    <origin xyz="0 -0.1 -0.25"/><axis xyz="1 0 0"/>
  </joint>
  <link name="right_foot">
    <inertial><mass value="0.5"/><inertia ixx="0.001" ixy="0" ixz="0" iyy="0.001" iyz="0" izz="0.001"/></inertial>
  </link>
</robot>
)";
}

TEST_F(UrdfConversion, AddsTheFreeJointFloorSolesAndMotorsAndRotatesTheInertial) {
  write(two_legs());
  const auto before = std::distance(fs::directory_iterator(dir_), fs::directory_iterator());
  std::unique_ptr<mjModel, decltype(&mj_deleteModel)> model(load_urdf_model(settings_), mj_deleteModel);
  EXPECT_EQ(std::distance(fs::directory_iterator(dir_), fs::directory_iterator()), before) << "nothing written";
  const mjModel* m = model.get();

  const int base = mj_name2id(m, mjOBJ_BODY, "base");
  ASSERT_EQ(base, 1);
  EXPECT_EQ(m->jnt_type[m->body_jntadr[base]], mjJNT_FREE);
  // The lower sole on the floor: the left, its bottom 0.01 m below a foot frame turned 0.2 rad
  // about x, 0.3 m below the trunk (the right one is 0.26 m below).
  EXPECT_NEAR(m->qpos0[2], 0.3 + 0.01 * std::cos(0.2), 1e-15);

  // The inertia about the COM in the link frame: R I R^T, R = Rz(yaw) Ry(pitch) Rx(roll).
  Eigen::Matrix3d in_frame;
  in_frame << 0.02, 0.001, -0.002, 0.001, 0.03, 0.0005, -0.002, 0.0005, 0.04;
  const Eigen::Matrix3d r = (Eigen::AngleAxisd(1.1, Eigen::Vector3d::UnitZ()) *
                             Eigen::AngleAxisd(-0.5, Eigen::Vector3d::UnitY()) *
                             Eigen::AngleAxisd(0.3, Eigen::Vector3d::UnitX()))
                                .toRotationMatrix();
  const Eigen::Matrix3d expected = r * in_frame * r.transpose();
  // MuJoCo keeps the principal axes of its own eigen-decomposition (good to ~3e-7 here): compare
  // with MuJoCo given that tensor directly, which must agree to rounding.
  const fs::path reference = dir_ / "reference.xml";
  std::ofstream(reference) << fmt::format(
      "<mujoco><worldbody><body name=\"b\"><freejoint/><inertial pos=\"0 0 0\" mass=\"2\" "
      "fullinertia=\"{} {} {} {} {} {}\"/></body></worldbody></mujoco>",
      expected(0, 0), expected(1, 1), expected(2, 2), expected(0, 1), expected(0, 2), expected(1, 2));
  std::unique_ptr<mjModel, decltype(&mj_deleteModel)> given(mj_loadXML(reference.c_str(), nullptr, nullptr, 0),
                                                            mj_deleteModel);
  ASSERT_NE(given, nullptr);
  EXPECT_LT((body_inertia(m, base) - body_inertia(given.get(), 1)).norm(), 1e-12 * expected.norm());
  EXPECT_LT((body_inertia(m, base) - expected).norm(), 1e-6 * expected.norm()) << body_inertia(m, base);
  EXPECT_GT(std::abs(expected(0, 1)), 1e-3) << "the test's rotation mixes the axes";
  EXPECT_LT((Vec3(m->body_ipos + 3 * base) - Eigen::Vector3d(0.01, 0.02, 0.03)).norm(), 1e-15);
  EXPECT_DOUBLE_EQ(m->body_mass[base], 2.0);

  // The floor: a level plane on the world body.
  EXPECT_EQ(m->geom_bodyid[0], 0);
  EXPECT_EQ(m->geom_type[0], mjGEOM_PLANE);

  // Joints: the revolute one limited, the continuous one not; a motor limited at the effort, the
  // other without a ctrlrange (RobotModel gives that joint robot.yaml's rated_torque as its limit).
  const int left = mj_name2id(m, mjOBJ_JOINT, "left_hip"), right = mj_name2id(m, mjOBJ_JOINT, "right_hip");
  ASSERT_GE(left, 0);
  ASSERT_GE(right, 0);
  EXPECT_TRUE(m->jnt_limited[left]);
  EXPECT_DOUBLE_EQ(m->jnt_range[2 * left], -1.0);
  EXPECT_DOUBLE_EQ(m->jnt_range[2 * left + 1], 1.5);
  EXPECT_FALSE(m->jnt_limited[right]);
  EXPECT_EQ(Eigen::Vector3d(Vec3(m->jnt_axis + 3 * left)), Eigen::Vector3d::UnitY());
  ASSERT_EQ(m->nu, 2);
  EXPECT_EQ(m->actuator_trnid[0], left);
  EXPECT_DOUBLE_EQ(m->actuator_ctrlrange[1], 3.5);
  EXPECT_EQ(m->actuator_trnid[2], right);
  EXPECT_FALSE(m->actuator_ctrllimited[1]);

  // Each foot: one box, robot.yaml's sole rectangle as its bottom face (the mesh is replaced).
  for (const char* foot : {"left_foot", "right_foot"}) {
    const int body = mj_name2id(m, mjOBJ_BODY, foot);
    int boxes = 0;
    for (int g = 0; g < m->ngeom; ++g) {
      if (m->geom_bodyid[g] != body) continue;
      ++boxes;
      EXPECT_EQ(m->geom_type[g], mjGEOM_BOX);
      EXPECT_NEAR(m->geom_pos[3 * g] - m->geom_size[3 * g], -0.04, 1e-15);
      EXPECT_NEAR(m->geom_pos[3 * g] + m->geom_size[3 * g], 0.06, 1e-15);
      EXPECT_NEAR(m->geom_size[3 * g + 1], 0.03, 1e-15);
      EXPECT_NEAR(m->geom_pos[3 * g + 2] - m->geom_size[3 * g + 2], -0.01, 1e-15);
    }
    EXPECT_EQ(boxes, 1) << foot;
  }
}

TEST_F(UrdfConversion, RefusalsNameTheFileAndTheElement) {
  const std::string file = settings_.model.string();
  std::string e = error_of(two_legs(""));
  EXPECT_NE(e.find(file), std::string::npos) << e;
  EXPECT_NE(e.find("left_hip"), std::string::npos) << e;

  e = error_of(two_legs("<limit lower=\"-1\" upper=\"1\" effort=\"0\" velocity=\"1\"/>"));
  EXPECT_NE(e.find(file + ": joint 'left_hip': <limit effort> must be a positive torque"), std::string::npos) << e;

  settings_.left.body = "left_toe";
  e = error_of(two_legs());
  EXPECT_NE(e.find("feet.left.body: no link 'left_toe' in two-legs.urdf"), std::string::npos) << e;
  settings_.left.body = "left_foot";

  settings_.trunk = "left_foot";
  e = error_of(two_legs());
  EXPECT_NE(e.find("trunk: link 'left_foot' is not the root link of two-legs.urdf ('base')"), std::string::npos) << e;
  settings_.trunk = "base";

  e = error_of(two_legs().substr(0, 300));
  EXPECT_NE(e.find(file + ":"), std::string::npos) << e;

  // A collision mesh is no refusal: one that does not resolve is dropped, with a note.
  std::string mesh_on_trunk = two_legs();
  mesh_on_trunk.replace(mesh_on_trunk.find("<box size=\"0.2 0.3 0.4\"/>"), 25, "<mesh filename=\"t.stl\"/>");
  EXPECT_EQ(error_of(mesh_on_trunk), "(accepted)");
  write(mesh_on_trunk);
  EXPECT_EQ(convert_urdf(settings_).notes,
            std::vector<std::string>{file + ": link 'base': collision mesh 't.stl' dropped: file not found: " +
                                     (dir_ / "t.stl").string()});
}

}  // namespace
}  // namespace pedilab

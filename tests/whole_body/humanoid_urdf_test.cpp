// MuJoCo's humanoid as a URDF (models/mujoco-humanoid/humanoid.urdf, made by pedilab-mjcf2urdf from
// its MJCF): the committed file is what the tool makes, it is the MJCF's robot (joints, ranges, axes,
// masses, body poses, torque limits) but for the joint links' 0.1 g each and what URDF cannot carry,
// and with a robot.yaml of only model, trunk, feet, soles, posture and held joints it plans and passes
// the whole-body check, its torque ratios against its <limit effort> those of the MJCF's forceranges.
#include <gtest/gtest.h>

#include <cmath>

#include <unistd.h>

#include <cstdlib>
#include <filesystem>
#include <iostream>
#include <memory>

#include <fmt/format.h>

#include "core/robot/model_planner_settings.hpp"
#include "core/robot/robot_data.hpp"
#include "core/robot/robot_model.hpp"
#include "core/whole_body/whole_body_pipeline.hpp"
#include "experiments/plan/plan_runner.hpp"
#include "experiments/registry/default_registries.hpp"
#include "tests/support/cli_runner.hpp"
#include "tests/support/scenarios.hpp"

namespace pedilab {
namespace {

namespace fs = std::filesystem;

const fs::path kHumanoid = fs::path(PEDILAB_SOURCE_DIR) / "models" / "mujoco-humanoid";

std::shared_ptr<const RobotModel> from_mjcf() {
  static const auto model = RobotModel::load(kHumanoid / "robot.yaml");
  return model;
}
std::shared_ptr<const RobotModel> from_urdf() {
  static const auto model = RobotModel::load(kHumanoid / "robot-urdf.yaml");
  return model;
}

TEST(HumanoidUrdf, TheToolRegeneratesTheCommittedUrdfByteForByte) {
  const fs::path out = fs::temp_directory_path() / ("pedilab-" + std::to_string(::getpid()) + "-humanoid.urdf");
  const std::string command =
      fmt::format("{} '{}' --output '{}'", PEDILAB_MJCF2URDF, (kHumanoid / "humanoid.xml").string(), out.string());
  ASSERT_EQ(std::system(command.c_str()), 0) << command;
  const std::string regenerated = test::read_file(out);
  fs::remove(out);
  EXPECT_TRUE(regenerated == test::read_file(kHumanoid / "humanoid.urdf"))
      << "models/mujoco-humanoid/humanoid.urdf is stale or edited by hand: run `cmake --build <build> --target "
         "regenerate-models`";
}

TEST(HumanoidUrdf, IsTheMjcfsRobotButForItsJointLinks) {
  const auto a = from_mjcf(), b = from_urdf();
  ASSERT_EQ(a->joints().size(), 21u);
  ASSERT_EQ(b->joints().size(), a->joints().size());
  // One 0.1 g link per joint (MuJoCo needs a mass on every moving body).
  EXPECT_NEAR(b->total_mass(), a->total_mass() + 21 * 1e-4, 1e-9);
  RobotData da(a), db(b);
  da.qpos() = a->nominal_configuration();
  db.qpos() = b->nominal_configuration();
  da.update_kinematics();
  db.update_kinematics();
  const mjModel* ma = a->mj();
  const mjModel* mb = b->mj();
  for (std::size_t j = 0; j < a->joints().size(); ++j) {
    const RobotJoint& ja = a->joints()[j];
    const RobotJoint& jb = b->joints()[j];
    EXPECT_EQ(jb.name, ja.name) << "the MJCF's joint order";
    EXPECT_EQ(jb.range.lower, ja.range.lower) << ja.name;
    EXPECT_EQ(jb.range.upper, ja.range.upper) << ja.name;
    EXPECT_EQ(jb.nominal, ja.nominal) << ja.name;
    EXPECT_EQ(jb.held, ja.held) << ja.name;
    // The URDF's effort is the MJCF servo's forcerange.
    EXPECT_EQ(ja.torque_limit.source, "forcerange") << ja.name;
    EXPECT_EQ(jb.torque_limit.source, "<limit effort>") << ja.name;
    EXPECT_EQ(jb.torque_limit.upper, ja.torque_limit.upper) << ja.name;
    EXPECT_EQ(jb.torque_limit.lower, ja.torque_limit.lower) << ja.name;
    EXPECT_EQ(mb->dof_armature[jb.dof], 0.0) << "URDF has no armature";
    EXPECT_EQ(mb->jnt_stiffness[jb.id], 0.0) << "nor joint springs";
  }
  EXPECT_GT(ma->dof_armature[a->joints()[0].dof], 0.0);
  // Every MJCF body is a URDF link at the same frame: poses relative to the trunk at the nominal
  // posture, and the bodies' masses and COMs.
  const auto relative = [](const RobotData& d, const RobotModel& m, int body) {
    const Eigen::Matrix3d r = d.body_rotation(m.trunk_body());
    const Eigen::Vector3d origin = d.body_position(m.trunk_body());
    return std::pair<Eigen::Vector3d, Eigen::Matrix3d>(r.transpose() * (d.body_position(body) - origin),
                                                       r.transpose() * d.body_rotation(body));
  };
  double largest = 0.0;
  for (int body = 1; body < ma->nbody; ++body) {
    const char* name = mj_id2name(ma, mjOBJ_BODY, body);
    const int other = mj_name2id(mb, mjOBJ_BODY, name);
    ASSERT_GE(other, 0) << name;
    const auto [pa, ra] = relative(da, *a, body);
    const auto [pb, rb] = relative(db, *b, other);
    largest = std::max({largest, (pa - pb).norm(), (ra - rb).norm()});
    EXPECT_NEAR(mb->body_mass[other], ma->body_mass[body], 1e-15 * ma->body_mass[body]) << name;
  }
  EXPECT_LT(largest, 1e-14) << "[m], rotation";
  for (StepFoot foot : {StepFoot::Left, StepFoot::Right}) {
    const Eigen::Vector3d sa = da.sole_centre(foot) - da.body_position(a->trunk_body());
    const Eigen::Vector3d sb = db.sole_centre(foot) - db.body_position(b->trunk_body());
    EXPECT_LT((sa - sb).norm(), 1e-14) << "the same sole rectangles in the same foot frames";
  }
}

TEST(HumanoidUrdf, PlansAndPassesTheWholeBodyCheckWithTheMjcfsTorqueRatios) {
  const Scenario walk = load_scenario(test::scenario_folder() / "mujoco-humanoid" / "walk-forward.yaml");
  WholeBodyMetrics metrics[2];
  int i = 0;
  for (const auto& model : {from_mjcf(), from_urdf()}) {
    const auto planner = default_registries().planners.create("bcr", planner_settings_for(*model));
    const auto workspace = planner->make_workspace();
    const PlanRun run = run_plan("bcr", *planner, *workspace, walk);
    ASSERT_TRUE(run.unsolved().empty());
    std::vector<WholeBodyTarget> targets;
    sample_plan_targets(run.plans, kWholeBodySamplePeriod, targets);
    const WholeBodyResult r = run_whole_body(model, targets);
    ASSERT_TRUE(r.ik_ok()) << r.metrics.ik_failures.front().message;
    metrics[i++] = r.metrics;
  }
  const WholeBodyMetrics& urdf = metrics[1];
  std::cout << fmt::format("humanoid URDF walk-forward / bcr whole body: ZMP error RMS {:.1f} mm (MJCF {:.1f}), peak "
                           "torque {:.0f} % of {} N m ({}, {}; MJCF {:.0f} %)\n",
                           1e3 * urdf.zmp_error_rms, 1e3 * metrics[0].zmp_error_rms, 100 * urdf.torque_ratio_max,
                           urdf.torque_ratio_max_limit, urdf.torque_ratio_max_joint, urdf.torque_ratio_max_limit_source,
                           100 * metrics[0].torque_ratio_max);
  EXPECT_EQ(urdf.torque_ratio_max_joint, metrics[0].torque_ratio_max_joint);
  EXPECT_EQ(urdf.torque_ratio_max_limit_source, "<limit effort>");
  EXPECT_EQ(urdf.torque_ratio_max_limit, 20.0);
  // The same motion; the torques differ by what the URDF cannot carry: the MJCF's joint springs
  // (towards the zero posture: 6 N m/rad at the ankle pitch, 2.1 N m at its nominal -20 deg),
  // damping and armature (0.01 kg m^2 per joint). Measured: the right ankle pitch's peak ratio 3.75
  // from the URDF, 3.88 from the MJCF (both at 0.728 s); 6 and 5 joints over their limits (the
  // left hip roll at 1.018 from the URDF, 0.997 from the MJCF).
  EXPECT_NEAR(urdf.torque_ratio_max, metrics[0].torque_ratio_max, 0.2);
  EXPECT_NEAR(urdf.zmp_error_rms, metrics[0].zmp_error_rms, 1e-3);
  EXPECT_LE(std::abs(static_cast<int>(urdf.joints_over_rating) - static_cast<int>(metrics[0].joints_over_rating)), 1);
}

}  // namespace
}  // namespace pedilab

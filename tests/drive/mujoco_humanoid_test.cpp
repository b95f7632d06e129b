// The second robot, MuJoCo's humanoid (models/mujoco-humanoid: 40.8 kg, position servos in its
// MJCF), on its own scenario (experiments/scenarios/mujoco-humanoid), with a robot.yaml of only what
// the model cannot say (the driver's settings all from the MJCF): bcr plans it, the whole-body check
// runs (IK converges on every sample, the inverse-dynamics ZMP inside the support nearly all the
// time, the ankles asked for twice their limit), and the online drive walks it without falling. The
// same robot as a URDF (torque motors, gains derived from the model, pedilab's contact and step)
// walks the scenario online too.
#include <gtest/gtest.h>

#include <iostream>

#include <fmt/format.h>

#include "core/driver/drive_metrics.hpp"
#include "core/driver/driver_defaults.hpp"
#include "core/driver/simulated_drive.hpp"
#include "core/robot/model_planner_settings.hpp"
#include "core/whole_body/whole_body_pipeline.hpp"
#include "experiments/plan/plan_runner.hpp"
#include "experiments/registry/default_registries.hpp"
#include "tests/support/scenarios.hpp"

namespace pedilab {
namespace {

std::shared_ptr<const RobotModel> humanoid() {
  static const auto model = RobotModel::load(std::string(PEDILAB_SOURCE_DIR) + "/models/mujoco-humanoid/robot.yaml");
  return model;
}

std::shared_ptr<const RobotModel> humanoid_urdf() {
  static const auto model =
      RobotModel::load(std::string(PEDILAB_SOURCE_DIR) + "/models/mujoco-humanoid/robot-urdf.yaml");
  return model;
}

Scenario humanoid_walk() { return load_scenario(test::scenario_folder() / "mujoco-humanoid" / "walk-forward.yaml"); }

struct Planned {
  std::unique_ptr<const Planner> planner;
  std::unique_ptr<PlannerWorkspace> workspace;
  PlanRun run;
};

Planned planned(const std::shared_ptr<const RobotModel>& model = humanoid()) {
  Planned p;
  p.planner = default_registries().planners.create("bcr", planner_settings_for(*model));
  p.workspace = p.planner->make_workspace();
  p.run = run_plan("bcr", *p.planner, *p.workspace, humanoid_walk());
  return p;
}

TEST(MujocoHumanoid, LoadsWithPositionServosOnEveryJoint) {
  const auto model = humanoid();
  EXPECT_NEAR(model->total_mass(), 40.844, 1e-3) << "the original's masses (the feet's inertials as given)";
  EXPECT_EQ(model->joints().size(), 21u);
  const MujocoRobot robot(model);
  for (std::size_t j = 0; j < robot.servos().size(); ++j) {
    EXPECT_EQ(robot.servos()[j].kind, ServoKind::PositionServo) << model->joints()[j].name;
  }
  const JointServo& hip = robot.servos()[static_cast<std::size_t>(model->joint_index("left_hip_y"))];
  EXPECT_EQ(hip.tau_upper, 120.0) << "the original motor's gear x ctrlrange";
  EXPECT_EQ(hip.kp, 12000.0) << "no stability reduction on a hip";
}

TEST(MujocoHumanoid, ItsRobotYamlSaysOnlyWhatTheModelCannotSay) {
  const RobotSettings& yaml = humanoid()->settings();
  EXPECT_FALSE(yaml.rated_torque);
  EXPECT_FALSE(yaml.driver.servo || yaml.driver.friction || yaml.driver.torsional_friction ||
               yaml.driver.contact_time_constant || yaml.driver.timestep || yaml.driver.substeps);
  // The values the earlier robot.yaml stated (its drive is the same bit for bit): the contact now the
  // MJCF's, the step pedilab's (the MJCF's 5 ms does not divide the 1 ms control period).
  const MujocoRobotSettings s = mujoco_robot_settings_for(*humanoid());
  EXPECT_EQ(s.friction, 0.9);
  EXPECT_EQ(s.torsional_friction, 0.005);
  EXPECT_EQ(s.contact_time_constant, 0.002);
  EXPECT_EQ(s.contact_damping_ratio, 1.0);
  EXPECT_EQ(s.timestep, 0.0005);
  EXPECT_EQ(s.substeps, 2);
  for (SettingSource source : {s.sources.friction, s.sources.torsional_friction, s.sources.contact}) {
    EXPECT_EQ(source, SettingSource::Model);
  }
  EXPECT_EQ(s.sources.timestep, SettingSource::PedilabDefault);
  EXPECT_EQ(s.sources.substeps, SettingSource::PedilabDefault);
  EXPECT_TRUE(s.motor_gains.empty()) << "position servos: the model's gains";
  ASSERT_EQ(s.notes.size(), 1u) << "the step's";
  for (const RobotJoint& joint : humanoid()->joints()) EXPECT_EQ(joint.torque_limit.source, "forcerange") << joint.name;
  EXPECT_EQ(humanoid()->joints()[static_cast<std::size_t>(humanoid()->joint_index("left_ankle_y"))].torque_limit.upper, 20.0);
}

TEST(MujocoHumanoid, PlansAndPassesTheWholeBodyCheck) {
  const Planned p = planned();
  ASSERT_TRUE(p.run.unsolved().empty());
  std::vector<WholeBodyTarget> targets;
  sample_plan_targets(p.run.plans, kWholeBodySamplePeriod, targets);
  const WholeBodyResult r = run_whole_body(humanoid(), targets);
  const WholeBodyMetrics& m = r.metrics;
  std::cout << fmt::format("humanoid walk-forward / bcr whole body: ZMP error RMS {:.1f} mm, outside the support {:.3f} "
                           "of {:.2f} s, least margin {:.1f} mm, peak torque {:.0f} % ({})\n",
                           1e3 * m.zmp_error_rms, m.zmp_margin.violation_time, m.duration, 1e3 * m.zmp_margin.min,
                           100 * m.torque_ratio_max, m.torque_ratio_max_joint);
  ASSERT_TRUE(r.ik_ok()) << r.metrics.ik_failures.front().message;
  EXPECT_FALSE(m.fz_negative());
  // The support is the sole cut to what the ankles hold (robot.yaml: 49.9 mm about the ankle), so
  // the swing starts later (the first at 0.605 s, 0.515 on the whole box sole) and is faster: the
  // legs' inertia moves the inverse-dynamics ZMP out of the narrow support. Reached: 0.237 s of
  // 4.1 s outside (5.8 %), least margin -141 mm (at 0.728 s, 0.19 m behind the stance ankle); ZMP
  // error RMS 32.7 mm.
  EXPECT_LT(m.zmp_margin.violation_time, 0.07 * m.duration) << "inverse-dynamics ZMP outside the support [s]";
  EXPECT_GT(m.zmp_margin.min, -0.16) << "[m]";
  EXPECT_LT(m.zmp_error_rms, 0.035) << "[m]";
  // Against each joint's own limit (its servo's forcerange), the plan asks more of the ankles than
  // they have: the right ankle pitch 77.6 N m of its 20 (3.88) at that instant, the right knee 1.52,
  // the right hip roll 1.22, the left ankle pitch 1.17, the right ankle roll 1.08 (docs/robots.md, "A
  // second robot").
  EXPECT_EQ(m.torque_ratio_max_joint, "right_ankle_y");
  EXPECT_EQ(m.torque_ratio_max_limit, 20.0);
  EXPECT_EQ(m.torque_ratio_max_limit_source, "forcerange");
  EXPECT_NEAR(m.torque_ratio_max, 3.88, 0.05);
  EXPECT_EQ(m.joints_over_rating, 5u);
}

TEST(MujocoHumanoid, WalksItsScenarioOnlineWithoutFalling) {
  const auto model = humanoid();
  Planned p = planned();
  SimulatedDrive sim(model);
  const Scenario scenario = humanoid_walk();
  const DriveResult& r = sim.drive.online(*p.planner, *p.workspace, scenario.initial, scenario.steps, DriveSettings{});
  const DriveMetrics m = measure_drive(*model, r, sim.robot.contact_threshold());
  std::cout << fmt::format("humanoid walk-forward / bcr online: {} at {:.3f} s; ZMP error RMS {:.1f} mm; COM error max "
                           "{:.1f} mm; slip max {:.1f} mm; peak torque {:.0f} % ({})\n",
                           to_string(r.end), r.end_time, 1e3 * m.zmp_error_rms, 1e3 * m.com_error_max,
                           1e3 * m.foot_slip_max, 100 * m.torque_ratio_max, m.torque_ratio_max_joint);
  ASSERT_EQ(r.end, DriveEnd::Completed) << (r.fall ? r.fall->detail : r.failure);
  EXPECT_FALSE(r.fell());
  // Reached (velocity feed-forward in the servos' setpoints): COM error max 25.6 mm, foot slip max 11.7 mm.
  EXPECT_LT(m.com_error_max, 0.03) << "[m]";
  EXPECT_LT(m.foot_slip_max, 0.015) << "[m]";
  EXPECT_LE(m.torque_ratio_max, 1.0 + 1e-12) << "the servos saturate at their forcerange";
}

// The URDF (torque motors limited by <limit effort>) with the URDF robot.yaml (no driver keys):
// gains derived from each joint's limit and inertia, pedilab's contact and 0.5 ms step.
TEST(MujocoHumanoid, TheUrdfWithDerivedGainsWalksItsScenarioOnline) {
  const auto model = humanoid_urdf();
  const MujocoRobotSettings s = mujoco_robot_settings_for(*model);
  for (SettingSource source : {s.sources.friction, s.sources.torsional_friction, s.sources.contact, s.sources.timestep}) {
    EXPECT_EQ(source, SettingSource::PedilabDefault);
  }
  EXPECT_EQ(s.timestep, kDefaultTimestep);
  EXPECT_EQ(s.friction, kDefaultFriction);
  ASSERT_EQ(s.motor_gains.size(), 21u);
  for (const MotorGains& g : s.motor_gains) EXPECT_EQ(g.source, SettingSource::PedilabDefault) << g.joint;
  // The full torque at 0.01 rad: the hip pitch 12000 N m/rad, the ankles 2000 (the MJCF servos' kp).
  EXPECT_DOUBLE_EQ(s.gains_of("left_hip_y")->gains.kp, 12000.0);
  EXPECT_DOUBLE_EQ(s.gains_of("left_ankle_y")->gains.kp, 2000.0);
  Planned p = planned(model);
  SimulatedDrive sim(model);
  const Scenario scenario = humanoid_walk();
  const DriveResult& online = sim.drive.online(*p.planner, *p.workspace, scenario.initial, scenario.steps, DriveSettings{});
  const DriveMetrics m = measure_drive(*model, online, sim.robot.contact_threshold());
  std::cout << fmt::format("humanoid URDF walk-forward / bcr online, derived gains: {} at {:.3f} s; ZMP error RMS {:.1f} "
                           "mm; COM error max {:.1f} mm (RMS {:.1f}); slip max {:.1f} mm; peak torque {:.0f} % ({})\n",
                           to_string(online.end), online.end_time, 1e3 * m.zmp_error_rms, 1e3 * m.com_error_max,
                           1e3 * m.com_error_rms, 1e3 * m.foot_slip_max, 100 * m.torque_ratio_max, m.torque_ratio_max_joint);
  ASSERT_EQ(online.end, DriveEnd::Completed) << (online.fall ? online.fall->detail : online.failure);
  // Reached: COM error max 82.8 mm, RMS 20.2 (the MJCF with its springs and tuned damping: 25.6),
  // slip 8.4 mm; on the whole box sole, before the support was cut to the ankles' hold, 42.9 mm.
  EXPECT_LT(m.com_error_max, 0.1) << "[m]";
  EXPECT_LT(m.foot_slip_max, 0.02) << "[m]";
  EXPECT_LE(m.torque_ratio_max, 1.0 + 1e-12) << "the motors saturate at their <limit effort>";
  // Playback, for the record: it falls (3.21 s), as the MJCF's does (3.12 s), the support ankle pitch at
  // its 20 N m (docs/robots.md, "A second robot").
  const DriveResult& playback = sim.drive.playback(p.run.plans, DriveSettings{});
  const DriveMetrics pm = measure_drive(*model, playback, sim.robot.contact_threshold());
  std::cout << fmt::format("humanoid URDF walk-forward / bcr playback, derived gains: {} at {:.3f} s; COM error max {:.1f} "
                           "mm\n",
                           to_string(playback.end), playback.end_time, 1e3 * pm.com_error_max);
}

}  // namespace
}  // namespace pedilab

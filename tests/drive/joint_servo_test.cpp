// The MJCF actuator kinds the driver runs (core/driver/joint_servo.hpp), on UT-mu2 and on a variant
// of it generated here whose joints have position servos with the same gains as the driver's PD:
// both have the same servos, both walk the forward walk, a position servo applies exactly the
// motor path's kp (q_ref - q) + kv (qd_ref - qd) (velocity feed-forward in its setpoint) within its
// ctrlrange and forcerange, a gain perturbation reaches its
// actuator, and every other kind (and gains given twice) is refused naming file, actuator and joint.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <memory>
#include <regex>

#include <fmt/format.h>

#include "core/driver/drive_metrics.hpp"
#include "core/driver/driver_defaults.hpp"
#include "core/driver/simulated_drive.hpp"
#include "tests/drive/drive_fixtures.hpp"
#include "tests/drive/ut_mu2_variant.hpp"
#include "tests/support/cli_runner.hpp"

namespace pedilab {
namespace {

namespace fs = std::filesystem;

constexpr const char* kKnee = "left_knee_flexion";

using test::UtMu2Variant;

void expect_walks(const std::shared_ptr<const RobotModel>& model, const std::string& what) {
  const test::PlannedScenario walk = test::planned("walk-forward");
  SimulatedDrive sim(model);
  const DriveResult& r = sim.drive.playback(walk.run.plans, DriveSettings{});
  const DriveMetrics m = measure_drive(*model, r, sim.robot.contact_threshold());
  std::cout << fmt::format("{}: {} at {:.3f} s; ZMP error RMS {:.1f} mm; COM error max {:.2f} mm; peak torque {:.0f} %\n",
                           what, to_string(r.end), r.end_time, 1e3 * m.zmp_error_rms, 1e3 * m.com_error_max,
                           100 * m.torque_ratio_max);
  ASSERT_EQ(r.end, DriveEnd::Completed) << what << ": " << (r.fall ? r.fall->detail : r.failure);
  EXPECT_FALSE(r.fell());
  // Reached (both kinds, the same loop): COM error max 5.3 mm as in drive_test.
  EXPECT_LT(m.com_error_max, 0.008) << what;
  EXPECT_LE(m.torque_ratio_max, 1.0 + 1e-12) << what;
}

TEST_F(UtMu2Variant, PositionServosWithTheDriversGainsGiveTheSameJointServos) {
  const auto motors = test::shipped_robot();
  use_position_servos();
  const auto servos = load();
  const MujocoRobot a(motors), b(servos);
  ASSERT_EQ(a.servos().size(), b.servos().size());
  for (std::size_t j = 0; j < a.servos().size(); ++j) {
    const std::string& joint = motors->joints()[j].name;
    EXPECT_EQ(a.servos()[j].kind, ServoKind::TorqueMotor) << joint;
    EXPECT_EQ(b.servos()[j].kind, ServoKind::PositionServo) << joint;
    // The stability reduction treats both alike (the explicit loop is the same).
    EXPECT_DOUBLE_EQ(a.servos()[j].kp, b.servos()[j].kp) << joint;
    EXPECT_DOUBLE_EQ(a.servos()[j].kd, b.servos()[j].kd) << joint;
    EXPECT_EQ(a.servos()[j].tau_lower, b.servos()[j].tau_lower) << joint;
    EXPECT_EQ(a.servos()[j].tau_upper, b.servos()[j].tau_upper) << joint;
  }
}

TEST_F(UtMu2Variant, MotorAndPositionServoModelsBothWalkTheForwardWalk) {
  expect_walks(test::shipped_robot(), "walk-forward / bcr playback, torque motors");
  use_position_servos();
  expect_walks(load(), "walk-forward / bcr playback, position servos");
}

TEST_F(UtMu2Variant, APositionServoAppliesTheMotorsPdWithinItsRanges) {
  use_position_servos();
  // A shoulder whose reference MuJoCo clamps to ctrlrange, the rest as generated; geared 2 to check
  // the actuator units (length = 2 q; kp, kv and forcerange scaled to keep the joint's the same).
  replace_actuator("right_shoulder_flexion",
                   R"(<general name="right_shoulder_flexion" joint="right_shoulder_flexion" gear="2" gaintype="fixed" )"
                   R"(biastype="affine" gainprm="750" biasprm="0 -750 -0.5" ctrllimited="true" ctrlrange="-0.002 0.002" )"
                   R"(forcelimited="true" forcerange="-2.4 2.4"/>)");
  const auto model = load();
  MujocoRobotSettings settings = mujoco_robot_settings_for(*model);
  settings.substeps = 1;  // one physics step per command: the torque of that one step
  MujocoRobot robot(model, settings);
  robot.reset(test::nominal_on_floor(model));
  const auto n = static_cast<Eigen::Index>(model->joints().size());
  for (int k = 0; k < 20; ++k) robot.step();  // settling: the joints move
  const RobotMeasurement before = robot.measurement();
  ASSERT_GT(before.joint_velocities.cwiseAbs().maxCoeff(), 1e-4) << "a velocity for kv to act on";
  const int knee = model->joint_index(kKnee);
  const int shoulder = model->joint_index("right_shoulder_flexion");
  Eigen::VectorXd position = before.joint_positions;
  position(knee) += 0.5;        // saturates at the forcerange
  position(shoulder) = 0.3;     // clamped to ctrlrange / gear = 0.001 rad
  position(model->joint_index("left_hip_flexion")) += 2e-4;  // within every range
  // A velocity reference on every joint, of both signs: it reaches the servo as feed-forward.
  Eigen::VectorXd velocity(n);
  for (Eigen::Index j = 0; j < n; ++j) velocity(j) = j % 2 == 0 ? 1.0 : -0.7;
  robot.command(position, velocity);
  robot.step();
  const RobotMeasurement& after = robot.measurement();
  int saturated = 0;
  for (Eigen::Index j = 0; j < n; ++j) {
    const JointServo& s = robot.servos()[static_cast<std::size_t>(j)];
    const std::string& joint = model->joints()[static_cast<std::size_t>(j)].name;
    ASSERT_EQ(s.kind, ServoKind::PositionServo) << joint;
    const int a = s.actuator;
    // The motor path's PD, plus what MuJoCo's clamp of the setpoint q_ref + (kv/kp) qd_ref to
    // ctrlrange / gear takes off (zero but on the shoulder).
    const double setpoint = position(j) + s.kd / s.kp * velocity(j);
    const double clamped = std::clamp(setpoint, robot.mj_model()->actuator_ctrlrange[2 * a] / s.gear,
                                      robot.mj_model()->actuator_ctrlrange[2 * a + 1] / s.gear);
    const double unsaturated = s.kp * (position(j) - before.joint_positions(j)) +
                               s.kd * (velocity(j) - before.joint_velocities(j)) + s.kp * (clamped - setpoint);
    const double expected = std::clamp(unsaturated, s.tau_lower, s.tau_upper);
    EXPECT_NEAR(after.joint_torques(j), expected, 1e-9 * (1.0 + std::abs(expected))) << joint;
    saturated += unsaturated != expected ? 1 : 0;
  }
  EXPECT_GE(saturated, 1) << "the knee saturated";
  const JointServo& s = robot.servos()[static_cast<std::size_t>(shoulder)];
  EXPECT_DOUBLE_EQ(s.gear, 2.0);
  EXPECT_DOUBLE_EQ(s.kp, 3000.0) << "gear^2 x the actuator's kp";
  EXPECT_DOUBLE_EQ(s.tau_upper, 4.8) << "gear x forcerange";
  EXPECT_LT(std::abs(after.joint_torques(shoulder)), 4.0) << "clamped reference: not saturated";
}

TEST_F(UtMu2Variant, AGainPerturbationScalesAPositionServosActuatorAndIsUndone) {
  use_position_servos();
  const auto model = load();
  MujocoRobot robot(model);
  const int a = robot.servos()[static_cast<std::size_t>(model->joint_index(kKnee))].actuator;
  const double kp = robot.mj_model()->actuator_gainprm[mjNGAIN * a];
  const double kv = -robot.mj_model()->actuator_biasprm[mjNBIAS * a + 2];
  ModelPerturbation p;
  p.servo_gain_scale = 1.2;
  robot.perturb(p);
  EXPECT_DOUBLE_EQ(robot.mj_model()->actuator_gainprm[mjNGAIN * a], 1.2 * kp);
  EXPECT_DOUBLE_EQ(robot.mj_model()->actuator_biasprm[mjNBIAS * a + 1], -1.2 * kp);
  EXPECT_DOUBLE_EQ(robot.mj_model()->actuator_biasprm[mjNBIAS * a + 2], -1.2 * kv);
  robot.perturb({});
  EXPECT_EQ(robot.mj_model()->actuator_gainprm[mjNGAIN * a], kp);
}

TEST_F(UtMu2Variant, OtherActuatorKindsAreRefusedNamingFileActuatorAndJoint) {
  const std::string accepted =
      "not accepted (accepted: <motor> (gain 1, no bias: the driver's PD) or a position servo (<position>, or "
      "<general> with gaintype fixed, biastype affine, biasprm [0, -kp, -kv]), without activation dynamics, on the "
      "joint itself, gear > 0)";
  // The knee's motor replaced by `element`, last (MuJoCo wants stateful actuators after the rest).
  const auto refused_as = [&](const std::string& element) {
    SetUp();
    replace_actuator(kKnee, "");
    mjcf_.insert(mjcf_.find("  </actuator>"), "    " + element + "\n");
    return refusal();
  };
  EXPECT_EQ(refused_as(R"(<velocity name="v" joint="left_knee_flexion" kv="10" ctrllimited="true" ctrlrange="-1 1"/>)"),
            "ut-mu2.xml: actuator 'v' of joint 'left_knee_flexion' is a velocity servo (<velocity>): " + accepted);
  EXPECT_EQ(refused_as(R"(<cylinder name="c" joint="left_knee_flexion" ctrllimited="true" ctrlrange="0 1"/>)"),
            "ut-mu2.xml: actuator 'c' of joint 'left_knee_flexion' is an actuator with activation dynamics (e.g. "
            "<cylinder>, or a <position> with a timeconst): " + accepted);
  EXPECT_EQ(refused_as(R"(<motor name="m" joint="left_knee_flexion" gear="-1" ctrllimited="true" ctrlrange="-1 1"/>)"),
            "ut-mu2.xml: actuator 'm' of joint 'left_knee_flexion' is geared -1: " + accepted);
  const std::string affine = refused_as(
      R"(<general name="g" joint="left_knee_flexion" gaintype="fixed" biastype="affine" gainprm="100" biasprm="0.5 -100 -1" )"
      R"(forcelimited="true" forcerange="-1 1"/>)");
  EXPECT_EQ(affine.rfind("ut-mu2.xml: actuator 'g' of joint 'left_knee_flexion' is an actuator with gaintype 0", 0), 0u)
      << affine;
  // A position servo without a force limit: the torque must saturate.
  EXPECT_EQ(refused_as(R"(<position name="p" joint="left_knee_flexion" kp="100"/>)"),
            "ut-mu2.xml: position servo 'p' of joint 'left_knee_flexion' has no forcerange: the joint torque must "
            "saturate (forcelimited=\"true\" forcerange=\"..\")");
  // MuJoCo 2.2's <position> (no kv) with a forcerange is accepted, undamped by the actuator.
  SetUp();
  replace_actuator(kKnee, R"(<position name="p" joint="left_knee_flexion" kp="100" forcelimited="true" forcerange="-4 4"/>)");
  {
    const auto model = load();
    const MujocoRobot robot(model);
    const JointServo& s = robot.servos()[static_cast<std::size_t>(model->joint_index(kKnee))];
    EXPECT_EQ(s.kind, ServoKind::PositionServo);
    EXPECT_EQ(s.kp, 100.0);
    EXPECT_EQ(s.kd, 0.0);
    EXPECT_EQ(s.tau_upper, 4.0);
  }
  // A tendon transmission on a walking joint.
  SetUp();
  replace_actuator(kKnee, R"(<motor name="t" tendon="knee_tendon" ctrllimited="true" ctrlrange="-1 1"/>)");
  insert_before_actuators(
      "  <tendon><fixed name=\"knee_tendon\"><joint joint=\"left_knee_flexion\" coef=\"1\"/></fixed></tendon>\n");
  EXPECT_EQ(refusal(), "ut-mu2.xml: actuator 't' of joint 'left_knee_flexion' acts through tendon 'knee_tendon': " +
                           accepted);
  // No actuator at all.
  EXPECT_EQ(refused_as(""), "ut-mu2.xml: joint 'left_knee_flexion' has no actuator (" +
                                accepted.substr(std::string("not accepted (").size()));
}

TEST_F(UtMu2Variant, GainsForAPositionServoInRobotYamlAreRefusedAsAmbiguous) {
  use_position_servos();
  replace_yaml("  # joint_servos:", "  joint_servos:\n    left_knee_flexion: {kp: 100, kd: 1}\n  #");
  const std::string twice = refusal();
  EXPECT_NE(twice.find("robot.yaml:"), std::string::npos) << twice;
  EXPECT_NE(twice.find(": driver.joint_servos.left_knee_flexion: joint 'left_knee_flexion' is driven by the position "
                       "servo 'left_knee_flexion' of ut-mu2.xml (kp 3000, kv 2): the driver adds no PD to it and does "
                       "not override the model's gains; change them in the MJCF and remove this entry"),
            std::string::npos)
      << twice;
  // The default servo gains with no motor to drive: a setting that does nothing.
  SetUp();
  use_position_servos();
  replace_yaml("driver:\n", "driver:\n  servo: {kp: 3000, kd: 2}\n");
  const std::string unused = refusal();
  EXPECT_NE(unused.find(": driver.servo: every joint of ut-mu2.xml has its own position servo: these gains would "
                        "drive nothing; remove driver.servo"),
            std::string::npos)
      << unused;
}

// Motors without robot.yaml gains get gains derived from the model: the joint's full torque (4.8 N m)
// at kDerivedGainFullTorqueError, critically damped on its inertia (the mass-matrix diagonal at the
// nominal posture), capped where the stability rule would cut them (the light wrists and ankles);
// a joint's own robot.yaml gains still win.
TEST_F(UtMu2Variant, AMotorWithoutGainsGetsGainsDerivedFromItsLimitAndInertia) {
  replace_yaml("  servo: {kp: 3000, kd: 2}", "");
  replace_yaml("  # joint_servos:", "  joint_servos:\n    right_knee_flexion: {kp: 1200, kd: 1.5}\n  #");
  const auto model = load();
  const MujocoRobotSettings settings = mujoco_robot_settings_for(*model);
  const mjModel* m = model->mj();
  std::unique_ptr<mjData, void (*)(mjData*)> d(mj_makeData(m), mj_deleteData);
  Eigen::Map<Eigen::VectorXd>(d->qpos, m->nq) = model->nominal_configuration();
  mj_fwdPosition(m, d.get());
  const double h = settings.timestep, bound = 4.0 * settings.stability_share;
  int capped = 0;
  for (const RobotJoint& joint : model->joints()) {
    const MotorGains* g = settings.gains_of(joint.name);
    ASSERT_NE(g, nullptr) << joint.name;
    if (joint.name == "right_knee_flexion") {
      EXPECT_EQ(g->source, SettingSource::RobotYaml);
      EXPECT_EQ(g->gains.kp, 1200.0);
      continue;
    }
    const double inertia = d->qM[m->dof_Madr[joint.dof]];
    EXPECT_EQ(g->source, SettingSource::PedilabDefault) << joint.name;
    EXPECT_NEAR(g->gains.kd, 2.0 * std::sqrt(g->gains.kp * inertia), 1e-12 * g->gains.kd) << "critically damped";
    const double load = (h * h * g->gains.kp + 2.0 * h * g->gains.kd) / inertia;
    EXPECT_LE(load, bound * (1.0 + 1e-12)) << joint.name;
    if (g->gains.kp < 4.8 / kDerivedGainFullTorqueError) {
      ++capped;
      EXPECT_NEAR(load, bound, 1e-9) << joint.name << ": capped no more than the rule needs";
    } else {
      EXPECT_DOUBLE_EQ(g->gains.kp, 480.0) << joint.name;
    }
  }
  EXPECT_EQ(capped, 6) << "the elbows (4) and the ankle abductions";
  const MujocoRobot robot(model, settings);
  for (std::size_t j = 0; j < model->joints().size(); ++j) {
    EXPECT_NEAR(robot.servos()[j].kp, settings.gains_of(model->joints()[j].name)->gains.kp,
                1e-9 * robot.servos()[j].kp)
        << "no stability reduction beyond rounding";
  }
}

}  // namespace
}  // namespace pedilab

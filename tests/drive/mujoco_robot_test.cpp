// The simulated robot on its own: standing still for 5 s on the nominal posture (ZMP at the COM
// projection, the floor carrying the weight), measurements against independent kinematics,
// torque saturation at the actuator limits, divergence stopping with an error, refused inputs.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <limits>

#include <fmt/format.h>

#include "core/driver/fall_detector.hpp"
#include "core/driver/mujoco_robot.hpp"
#include "tests/support/joint_servos.hpp"
#include "tests/drive/drive_fixtures.hpp"
#include "tests/support/cli_runner.hpp"

namespace pedilab {
namespace {

namespace fs = std::filesystem;

Eigen::VectorXd joint_part(const RobotModel& model, const Eigen::VectorXd& qpos) {
  Eigen::VectorXd q(model.joints().size());
  for (std::size_t j = 0; j < model.joints().size(); ++j) q(static_cast<Eigen::Index>(j)) = qpos(model.joints()[j].qpos);
  return q;
}

TEST(MujocoRobot, StandsStillOnTheNominalPostureForFiveSeconds) {
  const auto model = test::shipped_robot();
  MujocoRobot robot(model);
  const Eigen::VectorXd q0 = test::nominal_on_floor(model);
  robot.reset(q0);
  FallDetector detector(*model, FallSettings{});
  detector.start(robot.measurement().com.position.z(), robot.ground_height());
  const double weight = model->total_mass() * model->gravity();
  const double dt = robot.control_period();
  ASSERT_NEAR(dt, 1e-3, 1e-15);
  Eigen::Vector3d com_at_1s = Eigen::Vector3d::Zero();
  Eigen::Vector3d left_at_1s = Eigen::Vector3d::Zero(), right_at_1s = Eigen::Vector3d::Zero();
  double zmp_offset_max = 0.0, force_error_max = 0.0;
  for (int k = 1; k <= 5000; ++k) {
    robot.step();
    const RobotMeasurement& m = robot.measurement();
    ASSERT_FALSE(detector.check(m, m.time)) << "fell at t = " << m.time;
    ASSERT_LT(m.off_sole_contact_body, 0);
    if (k == 1000) {
      com_at_1s = m.com.position;
      left_at_1s = m.left.sole_centre;
      right_at_1s = m.right.sole_centre;
    }
    if (k > 1000) {  // after a second of settling the contacts
      ASSERT_TRUE(m.zmp_defined);
      zmp_offset_max = std::max(zmp_offset_max, (m.zmp - m.com.position.head<2>()).norm());
      force_error_max = std::max(force_error_max, std::abs(m.normal_force - weight) / weight);
    }
  }
  const RobotMeasurement& m = robot.measurement();
  // At rest the ZMP is the COM's ground projection; the floor carries the weight.
  // Reached: 0.05 mm after 1 s, 0.01 mm at 5 s; 0.011 % of the weight.
  EXPECT_LT(zmp_offset_max, 2e-4) << "measured ZMP against the COM projection after 1 s [m]";
  EXPECT_LT((m.zmp - m.com.position.head<2>()).norm(), 5e-5) << "at 5 s [m]";
  EXPECT_LT(force_error_max, 1e-3) << "sum of floor normal forces against m g, relative";
  EXPECT_NEAR(m.left.normal_force + m.right.normal_force, m.normal_force, 1e-9);
  EXPECT_GT(m.left.normal_force, 0.3 * weight);
  EXPECT_GT(m.right.normal_force, 0.3 * weight);
  EXPECT_LT((m.com.position - com_at_1s).norm(), 1e-3) << "the COM stays put";
  EXPECT_LT((m.left.sole_centre - left_at_1s).head<2>().norm(), 1e-4) << "no slip";
  EXPECT_LT((m.right.sole_centre - right_at_1s).head<2>().norm(), 1e-4) << "no slip";
  EXPECT_LT(m.com.velocity.norm(), 1e-3);
  std::cout << "standing 5 s: ZMP - COM projection max " << 1e3 * zmp_offset_max << " mm after 1 s, "
            << 1e3 * (m.zmp - m.com.position.head<2>()).norm() << " mm at 5 s; normal force error max "
            << 100 * force_error_max << " %\n";
}

TEST(MujocoRobot, MeasuresTheTrueComAndItsVelocity) {
  const auto model = test::shipped_robot();
  MujocoRobot robot(model);
  robot.reset(test::nominal_on_floor(model));
  RobotData check(model);
  // A push moves it; the measurements against independent kinematics of the simulated
  // configuration, and the COM velocity against the central difference of the COM positions.
  robot.set_external_force({20.0, -15.0, 0.0});
  std::vector<Eigen::Vector3d> positions, velocities;
  for (int k = 0; k < 150; ++k) {
    robot.step();
    const RobotMeasurement& m = robot.measurement();
    check.qpos() = Eigen::Map<const Eigen::VectorXd>(robot.mj_data()->qpos, model->nq());
    check.update_kinematics();
    ASSERT_LT((m.com.position - check.com()).norm(), 1e-12);
    for (StepFoot f : {StepFoot::Left, StepFoot::Right}) {
      ASSERT_LT((m.foot(f).sole_centre - check.sole_centre(f)).norm(), 1e-12);
    }
    positions.push_back(m.com.position);
    velocities.push_back(m.com.velocity);
  }
  const double dt = robot.control_period();
  for (std::size_t k = 1; k + 1 < positions.size(); ++k) {
    const Eigen::Vector3d central = (positions[k + 1] - positions[k - 1]) / (2.0 * dt);
    ASSERT_LT((central - velocities[k]).norm(), 1e-3 + 0.02 * velocities[k].norm()) << "step " << k;
  }
  EXPECT_GT(velocities.back().head<2>().norm(), 0.005) << "the push moved it";
}

TEST(MujocoRobot, SaturatesJointTorquesAtTheActuatorLimits) {
  const auto model = test::shipped_robot();
  MujocoRobot robot(model);
  const Eigen::VectorXd q0 = test::nominal_on_floor(model);
  robot.reset(q0);
  Eigen::VectorXd position = joint_part(*model, q0);
  const int knee = model->joint_index("left_knee_flexion");
  const int ankle = model->joint_index("right_ankle_flexion");
  ASSERT_GE(knee, 0);
  ASSERT_GE(ankle, 0);
  position(knee) += 0.5;   // far beyond what the servo can reach at once
  position(ankle) -= 0.5;
  robot.command(position, Eigen::VectorXd::Zero(position.size()));
  double peak = 0.0;
  for (int k = 0; k < 50; ++k) {
    robot.step();
    const Eigen::VectorXd& tau = robot.measurement().joint_torques;
    for (Eigen::Index j = 0; j < tau.size(); ++j) {
      ASSERT_GE(tau(j), test::servo_field(robot, &JointServo::tau_lower)(j) - 1e-12) << model->joints()[j].name;
      ASSERT_LE(tau(j), test::servo_field(robot, &JointServo::tau_upper)(j) + 1e-12) << model->joints()[j].name;
      peak = std::max(peak, std::abs(tau(j)));
    }
    if (k < 5) {
      EXPECT_DOUBLE_EQ(tau(knee), robot.servos()[static_cast<std::size_t>(knee)].tau_upper) << "saturated at the ctrlrange";
      EXPECT_DOUBLE_EQ(tau(ankle), robot.servos()[static_cast<std::size_t>(ankle)].tau_lower);
    }
  }
  EXPECT_DOUBLE_EQ(robot.servos()[static_cast<std::size_t>(knee)].tau_upper,
                   model->joints()[static_cast<std::size_t>(knee)].torque_limit.upper)
      << "the MJCF's ctrlrange is the joint's limit";
  EXPECT_EQ(model->joints()[static_cast<std::size_t>(knee)].torque_limit.upper, 4.8);
  // The simulation applied exactly the saturated torque.
  const mjModel* m = robot.mj_model();
  for (int a = 0; a < m->nu; ++a) {
    EXPECT_LE(std::abs(robot.mj_data()->actuator_force[a]),
              test::servo_field(robot, &JointServo::tau_upper).maxCoeff() + 1e-12);
  }
  EXPECT_DOUBLE_EQ(peak, test::servo_field(robot, &JointServo::tau_upper).maxCoeff());
}

TEST(MujocoRobot, ADivergingSimulationStopsWithAnError) {
  const auto model = test::shipped_robot();
  MujocoRobot robot(model);
  robot.reset(test::nominal_on_floor(model));
  // 1 MN throws the robot away faster than any joint can move: the speed guard stops it (before
  // MuJoCo's own bad-acceleration reset, which would restart the simulation silently).
  robot.set_external_force({1e6, 0.0, 0.0});
  try {
    for (int k = 0; k < 1000; ++k) robot.step();
    FAIL() << "a 1 MN push ran for 1 s without a divergence";
  } catch (const SimulationDiverged& e) {
    EXPECT_NE(std::string(e.what()).find("diverged"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("max_speed"), std::string::npos) << e.what();
  }
}

TEST(MujocoRobot, RefusesBadReferencesAndSettings) {
  const auto model = test::shipped_robot();
  MujocoRobot robot(model);
  const auto n = static_cast<Eigen::Index>(model->joints().size());
  Eigen::VectorXd position = Eigen::VectorXd::Zero(n);
  position(3) = std::numeric_limits<double>::quiet_NaN();
  EXPECT_THROW(robot.command(position, Eigen::VectorXd::Zero(n)), std::invalid_argument);
  EXPECT_THROW(robot.command(Eigen::VectorXd::Zero(n + 1), Eigen::VectorXd::Zero(n + 1)), std::invalid_argument);
  EXPECT_THROW(robot.reset(Eigen::VectorXd::Zero(3)), std::invalid_argument);
  const auto refused = [&](MujocoRobotSettings s) -> std::string {
    try {
      MujocoRobot r(model, s);
    } catch (const std::invalid_argument& e) {
      return e.what();
    }
    return "(accepted)";
  };
  const MujocoRobotSettings robot_settings = mujoco_robot_settings_for(*model);
  MujocoRobotSettings s = robot_settings;
  s.timestep = -1e-3;
  EXPECT_EQ(refused(s), "driver setting timestep: must be a positive number, got -0.001");
  s = robot_settings;
  s.contact_time_constant = s.timestep;  // below two timesteps
  EXPECT_EQ(refused(s), "driver setting contact_time_constant: must be at least two timesteps (0.001 s), got 0.0005");
  s = robot_settings;
  s.substeps = 0;
  EXPECT_EQ(refused(s), "driver setting substeps: must be >= 1, got 0");
  s = robot_settings;
  s.friction = std::numeric_limits<double>::quiet_NaN();
  EXPECT_EQ(refused(s), "driver setting friction: must be a positive number, got nan");
  s = robot_settings;
  s.motor_gains.front().gains.kp = -1.0;
  EXPECT_EQ(refused(s), fmt::format("driver setting motor_gains.{}.kp: must be >= 0, got -1", s.motor_gains.front().joint));
  s = robot_settings;
  s.motor_gains.pop_back();
  EXPECT_NE(refused(s).find("driver setting motor_gains: none for joint '"), std::string::npos) << refused(s);
  s = robot_settings;
  s.max_latency = -0.1;
  EXPECT_EQ(refused(s), "driver setting max_latency: must be >= 0, got -0.1");
  // Settings not from a robot have no step, friction nor servo gains: nothing robot-specific is a default.
  EXPECT_EQ(refused(MujocoRobotSettings{}), "driver setting timestep: must be a positive number, got 0");
}

TEST(MujocoRobot, ReducesServoGainsOnlyWhereTheExplicitLoopWouldBeUnstable) {
  const auto model = test::shipped_robot();
  const MujocoRobotSettings settings = mujoco_robot_settings_for(*model);
  MujocoRobot robot(model, settings);
  // Every joint's loop h^2 kp / I + 2 h kd / I stays within the stated share of the limit 4, and
  // a joint is reduced only when the nominal gains would exceed it.
  const mjModel* m = robot.mj_model();
  std::unique_ptr<mjData, void (*)(mjData*)> d(mj_makeData(m), mj_deleteData);
  Eigen::Map<Eigen::VectorXd>(d->qpos, m->nq) = model->nominal_configuration();
  mj_fwdPosition(m, d.get());
  const double h = settings.timestep;
  int reduced = 0;
  for (std::size_t j = 0; j < model->joints().size(); ++j) {
    const JointServo& servo = robot.servos()[j];
    const double inertia = d->qM[m->dof_Madr[model->joints()[j].dof]];
    const double load = (h * h * servo.kp + 2.0 * h * servo.kd) / inertia;
    EXPECT_LE(load, 4.0 * settings.stability_share + 1e-9) << model->joints()[j].name;
    const ServoGains& given = settings.gains_of(model->joints()[j].name)->gains;
    EXPECT_DOUBLE_EQ(servo.kp / given.kp, servo.kd / given.kd);
    if (servo.kp < given.kp) {
      ++reduced;
      EXPECT_NEAR(load, 4.0 * settings.stability_share, 1e-9) << "reduced no more than needed";
    }
  }
  EXPECT_LT(reduced, static_cast<int>(model->joints().size()) / 2) << "most joints keep the nominal gains";
}

TEST(MujocoRobot, RefusesAModelWithoutAFloor) {
  // A copy of the robot whose MJCF lacks the floor plane.
  const fs::path dir = fs::temp_directory_path() / ("pedilab-nofloor-" + std::to_string(::getpid()));
  fs::create_directories(dir);
  const fs::path source = fs::path(PEDILAB_SOURCE_DIR) / "models" / "ut-mu2";
  std::string mjcf = test::read_file(source / "ut-mu2.xml");
  const std::size_t floor = mjcf.find("<geom name=\"floor\"");
  ASSERT_NE(floor, std::string::npos);
  mjcf.erase(floor, mjcf.find("/>", floor) + 2 - floor);
  { std::ofstream(dir / "ut-mu2.xml") << mjcf; }
  fs::copy_file(source / "robot.yaml", dir / "robot.yaml", fs::copy_options::overwrite_existing);
  const auto model = RobotModel::load(dir / "robot.yaml");
  try {
    MujocoRobot robot(model);
    ADD_FAILURE() << "a model without a floor was accepted";
  } catch (const ConfigError& e) {
    EXPECT_NE(std::string(e.what()).find("no floor"), std::string::npos) << e.what();
  }
  fs::remove_all(dir);
}

}  // namespace
}  // namespace pedilab

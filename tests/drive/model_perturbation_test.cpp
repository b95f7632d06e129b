// Each field of a ModelPerturbation does what it says on the simulated robot, and only there: the
// mass scale changes each link's mass and inertia and the weight the floor carries; the trunk COM
// offset moves the robot's COM and, standing, its ZMP; the friction reaches the sole contacts; the
// gain scale the servos (a standing joint's sag shrinks by it); a latency of one control period
// delays the servo references by that period. A default perturbation restores the robot as
// modelled, bit for bit; bad perturbations are refused, naming the field.
#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <limits>

#include "core/driver/mujoco_robot.hpp"
#include "tests/support/joint_servos.hpp"
#include "tests/drive/drive_fixtures.hpp"

namespace pedilab {
namespace {

// Stands the robot on the nominal posture (on the floor) for `seconds`.
const RobotMeasurement& stand(MujocoRobot& robot, double seconds) {
  robot.reset(test::nominal_on_floor(test::shipped_robot()));
  const int steps = static_cast<int>(std::lround(seconds / robot.control_period()));
  for (int k = 0; k < steps; ++k) robot.step();
  return robot.measurement();
}

// One factor per link, spread over [0.9, 1.1] and different for each.
std::vector<double> mass_factors(const RobotModel& model) {
  std::vector<double> s(static_cast<std::size_t>(perturbed_link_count(model)));
  for (std::size_t i = 0; i < s.size(); ++i) s[i] = 1.0 + 0.1 * std::sin(1.7 * static_cast<double>(i) + 0.3);
  return s;
}

TEST(ModelPerturbation, MassScaleScalesEachLinksMassAndInertiaAndTheWeightOnTheFloor) {
  const auto model = test::shipped_robot();
  MujocoRobot robot(model);
  ModelPerturbation p;
  p.mass_scale = mass_factors(*model);
  robot.perturb(p);
  const mjModel* nominal = model->mj();
  const mjModel* m = robot.mj_model();
  double expected_mass = 0.0;
  for (int b = 1; b < m->nbody; ++b) {
    const double s = p.mass_scale[static_cast<std::size_t>(b - 1)];
    EXPECT_EQ(m->body_mass[b], s * nominal->body_mass[b]) << b;
    for (int k = 0; k < 3; ++k) EXPECT_EQ(m->body_inertia[3 * b + k], s * nominal->body_inertia[3 * b + k]) << b;
    expected_mass += s * nominal->body_mass[b];
  }
  EXPECT_NEAR(m->body_subtreemass[model->trunk_body()], expected_mass, 1e-12) << "MuJoCo's derived masses follow";
  EXPECT_GT(std::abs(expected_mass - model->total_mass()), 0.01) << "the factors change the total";
  EXPECT_EQ(nominal->body_mass[1], model->mj()->body_mass[1]) << "the shared model is untouched";
  // Standing, the floor carries the perturbed weight.
  const RobotMeasurement& standing = stand(robot, 1.0);
  const double weight = expected_mass * model->gravity();
  EXPECT_NEAR(standing.normal_force, weight, 1e-3 * weight);
  // The COM the simulation measures is the perturbed masses' (against the masses summed here).
  const mjData* d = robot.mj_data();
  Eigen::Vector3d moment = Eigen::Vector3d::Zero();
  for (int b = 1; b < m->nbody; ++b) moment += m->body_mass[b] * Eigen::Map<const Eigen::Vector3d>(d->xipos + 3 * b);
  EXPECT_LT((standing.com.position - moment / expected_mass).norm(), 1e-12);
}

TEST(ModelPerturbation, TheTrunkComOffsetMovesTheStandingRobotsComAndZmpByTheTrunksShare) {
  const auto model = test::shipped_robot();
  MujocoRobot nominal(model), offset(model);
  ModelPerturbation p;
  p.trunk_com_offset = {0.005, -0.003};
  offset.perturb(p);
  const double share = model->mj()->body_mass[model->trunk_body()] / model->total_mass();
  // At the same posture: the COM moves by the trunk's mass share of the offset (the trunk frame
  // turned into the world).
  nominal.reset(test::nominal_on_floor(model));
  offset.reset(test::nominal_on_floor(model));
  const Eigen::Vector3d shift = share * (offset.measurement().base_orientation * Eigen::Vector3d(0.005, -0.003, 0.0));
  EXPECT_LT((offset.measurement().com.position - nominal.measurement().com.position - shift).norm(), 1e-12);
  // Standing a second, the ZMP (the COM's ground projection at rest) moves with it.
  const Eigen::Vector2d zmp_nominal = stand(nominal, 1.0).zmp;
  const Eigen::Vector2d zmp_offset = stand(offset, 1.0).zmp;
  EXPECT_LT((zmp_offset - zmp_nominal - shift.head<2>()).norm(), 1e-4)
      << "ZMP moved by " << (zmp_offset - zmp_nominal).transpose() << ", the COM by " << shift.head<2>().transpose();
}

TEST(ModelPerturbation, FrictionReachesTheSoleContacts) {
  const auto model = test::shipped_robot();
  MujocoRobot robot(model);
  ModelPerturbation p;
  p.friction = 0.6;
  robot.perturb(p);
  stand(robot, 0.05);
  const mjData* d = robot.mj_data();
  const mjModel* m = robot.mj_model();
  int sole_contacts = 0;
  for (int i = 0; i < d->ncon; ++i) {
    const int b1 = m->geom_bodyid[d->contact[i].geom1], b2 = m->geom_bodyid[d->contact[i].geom2];
    const int foot = b1 == 0 ? b2 : b1;
    if (foot != model->foot_body(StepFoot::Left) && foot != model->foot_body(StepFoot::Right)) continue;
    ++sole_contacts;
    // mjContact::friction: both tangential directions, then the torsional one.
    EXPECT_EQ(d->contact[i].friction[0], 0.6);
    EXPECT_EQ(d->contact[i].friction[1], 0.6);
    EXPECT_EQ(d->contact[i].friction[2], 0.005) << "the torsional friction stays the robot's";
  }
  EXPECT_GE(sole_contacts, 8) << "both soles' corners";
  robot.perturb({});
  stand(robot, 0.05);
  for (int i = 0; i < robot.mj_data()->ncon; ++i) EXPECT_EQ(robot.mj_data()->contact[i].friction[0], 0.9);
}

TEST(ModelPerturbation, TheGainScaleReachesTheServosAndAStandingJointSagsLessByIt) {
  const auto model = test::shipped_robot();
  MujocoRobot nominal(model), stiffer(model);
  ModelPerturbation p;
  p.servo_gain_scale = 1.2;
  stiffer.perturb(p);
  for (double JointServo::*gain : {&JointServo::kp, &JointServo::kd}) {
    EXPECT_TRUE(test::servo_field(stiffer, gain).isApprox(1.2 * test::servo_field(nominal, gain), 1e-15));
  }
  // Standing, a knee carries the same gravity torque: its servo error shrinks by the gain.
  const int knee = model->joint_index("left_knee_flexion");
  const auto sag = [&](MujocoRobot& robot) {
    const RobotMeasurement& m = stand(robot, 1.0);
    return robot.servo_position_reference()(knee) - m.joint_positions(knee);
  };
  const double nominal_sag = sag(nominal), stiffer_sag = sag(stiffer);
  EXPECT_GT(std::abs(nominal_sag), 1e-4) << "the knee carries load";
  EXPECT_NEAR(nominal_sag / stiffer_sag, 1.2, 0.02);
}

TEST(ModelPerturbation, ALatencyOfOneControlPeriodDelaysTheServoReferencesByOnePeriod) {
  const auto model = test::shipped_robot();
  MujocoRobot prompt(model), late(model);
  ModelPerturbation p;
  p.latency = late.control_period();
  late.perturb(p);
  const Eigen::VectorXd q0 = test::nominal_on_floor(model);
  prompt.reset(q0);
  late.reset(q0);
  const auto n = static_cast<Eigen::Index>(model->joints().size());
  Eigen::VectorXd hold(n);
  for (std::size_t j = 0; j < model->joints().size(); ++j) hold(static_cast<Eigen::Index>(j)) = q0(model->joints()[j].qpos);
  Eigen::VectorXd previous_reference = hold;  // the prompt robot's, one step before
  for (int k = 0; k < 40; ++k) {
    // A different reference every period: a slow sine on every joint, with its velocity.
    const double t = k * prompt.control_period();
    const Eigen::VectorXd position = hold + 0.01 * std::sin(20.0 * t) * Eigen::VectorXd::Ones(n);
    const Eigen::VectorXd velocity = 0.2 * std::cos(20.0 * t) * Eigen::VectorXd::Ones(n);
    prompt.command(position, velocity);
    late.command(position, velocity);
    prompt.step();
    late.step();
    if (k == 0) {
      EXPECT_EQ(late.servo_position_reference(), hold) << "before the first command arrives: the reset posture";
      EXPECT_TRUE(late.servo_velocity_reference().isZero(0.0));
    } else {
      EXPECT_LT((late.servo_position_reference() - previous_reference).cwiseAbs().maxCoeff(), 1e-15) << k;
    }
    previous_reference = prompt.servo_position_reference();
  }
  // The prompt robot tracks the command of its own period.
  const Eigen::VectorXd last = hold + 0.01 * std::sin(20.0 * 39 * 1e-3) * Eigen::VectorXd::Ones(n);
  const Eigen::VectorXd last_velocity = 0.2 * std::cos(20.0 * 39 * 1e-3) * Eigen::VectorXd::Ones(n);
  const double h = prompt.settings().timestep;  // the last physics step started h into the period
  EXPECT_LT((prompt.servo_position_reference() - (last + h * last_velocity)).cwiseAbs().maxCoeff(), 1e-15);
}

TEST(ModelPerturbation, ADefaultPerturbationRestoresTheRobotAsModelledBitForBit) {
  const auto model = test::shipped_robot();
  MujocoRobot fresh(model), restored(model);
  ModelPerturbation p;
  p.mass_scale = mass_factors(*model);
  p.trunk_com_offset = {0.004, 0.002};
  p.friction = 0.7;
  p.servo_gain_scale = 0.85;
  p.latency = 0.0015;
  restored.perturb(p);
  restored.perturb({});
  const mjModel* a = fresh.mj_model();
  const mjModel* b = restored.mj_model();
  ASSERT_EQ(a->nbuffer, b->nbuffer);
  EXPECT_EQ(std::memcmp(a->buffer, b->buffer, static_cast<std::size_t>(a->nbuffer)), 0) << "the whole model";
  EXPECT_EQ(test::servo_field(fresh, &JointServo::kp), test::servo_field(restored, &JointServo::kp));
  EXPECT_EQ(restored.perturbation().latency, 0.0);
  const RobotMeasurement& x = stand(fresh, 0.3);
  const RobotMeasurement& y = stand(restored, 0.3);
  EXPECT_EQ(x.com.position, y.com.position);
  EXPECT_EQ(x.joint_torques, y.joint_torques);
}

TEST(ModelPerturbation, BadPerturbationsAreRefusedNamingTheFieldAndLeaveTheRobotUnperturbed) {
  const auto model = test::shipped_robot();
  MujocoRobot robot(model);
  const Eigen::VectorXd robot_kp = test::servo_field(robot, &JointServo::kp);
  const auto refused = [&](const ModelPerturbation& p) -> std::string {
    try {
      robot.perturb(p);
    } catch (const std::invalid_argument& e) {
      return e.what();
    }
    return "(accepted)";
  };
  const int links = perturbed_link_count(*model);
  ModelPerturbation p;
  p.mass_scale.assign(3, 1.0);
  EXPECT_EQ(refused(p), fmt::format("perturbation mass_scale: 3 factors, the robot has {} links (bodies 1..{})", links, links));
  p.mass_scale.assign(static_cast<std::size_t>(links), 1.0);
  p.mass_scale[0] = -0.5;
  EXPECT_EQ(refused(p), fmt::format("perturbation mass_scale[0] (body '{}'): must be a positive number, got -0.5",
                                    mj_id2name(model->mj(), mjOBJ_BODY, 1)));
  p = {};
  p.trunk_com_offset.x() = std::numeric_limits<double>::quiet_NaN();
  EXPECT_EQ(refused(p), "perturbation trunk_com_offset: must be finite, got (nan, 0)");
  p = {};
  p.friction = 0.0;
  EXPECT_EQ(refused(p), "perturbation friction: must be a positive number, got 0");
  p = {};
  p.servo_gain_scale = -1.0;
  EXPECT_EQ(refused(p), "perturbation servo_gain_scale: must be a positive number, got -1");
  p = {};
  p.latency = 0.06;
  EXPECT_EQ(refused(p), "perturbation latency: must be in [0, 0.05] s (the driver's max_latency), got 0.06");
  p = {};
  p.latency = std::numeric_limits<double>::quiet_NaN();
  EXPECT_NE(refused(p).find("perturbation latency"), std::string::npos);
  // Gains the explicit servo cannot hold at the timestep: refused, and the robot is as modelled.
  p = {};
  p.servo_gain_scale = 3.0;
  const std::string unstable = refused(p);
  EXPECT_EQ(unstable.rfind("perturbation servo_gain_scale 3: joint '", 0), 0u) << unstable;
  EXPECT_NE(unstable.find("would be unstable at the 0.0005 s timestep"), std::string::npos) << unstable;
  EXPECT_EQ(test::servo_field(robot, &JointServo::kp), robot_kp);
  EXPECT_EQ(robot.perturbation().servo_gain_scale, 1.0);
}

}  // namespace
}  // namespace pedilab

// The robot layer's sensors: the ankle force/torque sensors and the trunk IMU added to every model
// (MJCF with and without defaults, URDF), massless and leaving the physics bit for bit; their signs
// and magnitudes against the contact forces the driver sums (standing: the weight; pushed: the
// friction that holds the push; the centre of pressure), the IMU at rest reading +g upward, the
// ZMP from the sensors against the true one (UT-mu2 and MuJoCo's humanoid, whose feet weigh), and
// the sensor perturbations (latency exact to the period, noise of the stated size, bias).
#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <fstream>
#include <iostream>

#include <fmt/format.h>

#include "core/driver/drive_metrics.hpp"
#include "core/driver/simulated_drive.hpp"
#include "core/robot/model_planner_settings.hpp"
#include "tests/drive/drive_fixtures.hpp"
#include "tests/support/cli_runner.hpp"

namespace pedilab {
namespace {

namespace fs = std::filesystem;

std::shared_ptr<const RobotModel> humanoid() {
  static const auto model =
      RobotModel::load(fs::path(PEDILAB_SOURCE_DIR) / "models" / "mujoco-humanoid" / "robot.yaml");
  return model;
}

std::shared_ptr<const RobotModel> ut_mu2_from_urdf() {
  static const auto model = RobotModel::load(fs::path(PEDILAB_SOURCE_DIR) / "models" / "ut-mu2" / "robot-urdf.yaml");
  return model;
}

// The foot bodies' masses below the ankle sensors.
double foot_mass(const RobotModel& model, StepFoot foot) {
  const mjModel* m = model.mj();
  double mass = 0.0;
  for (int b = 1; b < m->nbody; ++b) {
    for (int a = b; a > 0; a = m->body_parentid[a]) {
      if (a == model.foot_body(foot)) {
        mass += m->body_mass[b];
        break;
      }
    }
  }
  return mass;
}

TEST(RobotSensors, EveryModelGetsAnkleForceTorqueSensorsAndATrunkImuAtTheBodyOrigins) {
  for (const auto& model : {test::shipped_robot(), ut_mu2_from_urdf(), humanoid()}) {
    const mjModel* m = model->mj();
    const RobotSensors& s = model->sensors();
    for (StepFoot foot : {StepFoot::Left, StepFoot::Right}) {
      const int site = s.foot(foot).site;
      EXPECT_EQ(m->site_bodyid[site], model->foot_body(foot));
      EXPECT_EQ(Eigen::Map<const Eigen::Vector3d>(m->site_pos + 3 * site), Eigen::Vector3d::Zero());
      EXPECT_EQ(m->site_quat[4 * site], 1.0);
      EXPECT_EQ(m->sensor_type[mj_name2id(m, mjOBJ_SENSOR, foot == StepFoot::Left ? "pedilab_left_ankle_force"
                                                                                    : "pedilab_right_ankle_force")],
                mjSENS_FORCE);
    }
    EXPECT_EQ(m->site_bodyid[s.imu_site], model->trunk_body());
    EXPECT_EQ(m->site_group[s.imu_site], 5) << "not drawn by default";
    EXPECT_EQ(m->geom_contype[s.floor_step_geom], 0);
    EXPECT_EQ(m->geom_conaffinity[s.floor_step_geom], 0);
  }
}

// A model split over files: the left foot in an <include> two folders down (paths relative to the
// main file's folder, as MuJoCo resolves them), a mesh in a meshdir. Expanded and compiled from
// MuJoCo's virtual file system under the model's path, both resolve, and the foot's sensor site is
// placed on the included body.
TEST(RobotSensors, IncludesAndMeshFoldersResolveAsFromTheFile) {
  const fs::path dir = fs::temp_directory_path() / ("pedilab-sensors-" + std::to_string(::getpid()));
  fs::create_directories(dir / "parts" / "feet");
  fs::create_directories(dir / "meshes");
  std::string mjcf = test::read_file(fs::path(PEDILAB_SOURCE_DIR) / "models/ut-mu2/ut-mu2.xml");
  const std::string foot_start = "<body name=\"left_foot\"";
  const auto begin = mjcf.find(foot_start);
  const auto end = mjcf.find("</body>", begin) + std::string("</body>").size();
  std::ofstream(dir / "parts" / "feet" / "left_foot.xml") << "<mujoco>\n" << mjcf.substr(begin, end - begin) << "\n</mujoco>\n";
  mjcf.replace(begin, end - begin, "<include file=\"parts/feet/left_foot.xml\"/>");
  // A tetrahedron (binary STL) as a visual-only geom on the trunk.
  {
    std::ofstream stl(dir / "meshes" / "tetra.stl", std::ios::binary);
    const float v[4][3] = {{0, 0, 0}, {0.01f, 0, 0}, {0, 0.01f, 0}, {0, 0, 0.01f}};
    const int faces[4][3] = {{0, 2, 1}, {0, 1, 3}, {0, 3, 2}, {1, 2, 3}};
    const std::string header(80, '\0');
    stl.write(header.data(), 80);
    const std::uint32_t n = 4;
    stl.write(reinterpret_cast<const char*>(&n), 4);
    for (const auto& f : faces) {
      const float normal[3] = {0, 0, 0};
      stl.write(reinterpret_cast<const char*>(normal), 12);
      for (int k : f) stl.write(reinterpret_cast<const char*>(v[k]), 12);
      const std::uint16_t attribute = 0;
      stl.write(reinterpret_cast<const char*>(&attribute), 2);
    }
  }
  mjcf.replace(mjcf.find("<worldbody>"), std::string("<worldbody>").size(),
               "<compiler meshdir=\"meshes\"/>\n  <asset><mesh name=\"tetra\" file=\"tetra.stl\"/></asset>\n  <worldbody>");
  mjcf.replace(mjcf.find("<freejoint name=\"root\"/>"), std::string("<freejoint name=\"root\"/>").size(),
               "<freejoint name=\"root\"/><geom type=\"mesh\" mesh=\"tetra\" contype=\"0\" conaffinity=\"0\"/>");
  std::ofstream(dir / "split.xml") << mjcf;
  std::string yaml = test::read_file(fs::path(PEDILAB_SOURCE_DIR) / "models/ut-mu2/robot.yaml");
  yaml.replace(yaml.find("model: ut-mu2.xml"), std::string("model: ut-mu2.xml").size(), "model: split.xml");
  std::ofstream(dir / "robot.yaml") << yaml;

  const auto model = RobotModel::load(dir / "robot.yaml");
  EXPECT_EQ(model->mj()->nmesh, 1);
  EXPECT_EQ(model->mj()->nbody, test::shipped_robot()->mj()->nbody);
  EXPECT_EQ(model->mj()->site_bodyid[model->sensors().foot(StepFoot::Left).site], model->foot_body(StepFoot::Left));
  EXPECT_STREQ(mj_id2name(model->mj(), mjOBJ_BODY, model->foot_body(StepFoot::Left)), "left_foot");

  // An include that does not resolve names the main file, its line and the path tried.
  std::ofstream(dir / "split.xml") << std::string(mjcf).replace(mjcf.find("parts/feet/left_foot.xml"), 24, "parts/missing.xml");
  try {
    RobotModel::load(dir / "robot.yaml");
    ADD_FAILURE() << "a missing include was accepted";
  } catch (const ConfigError& e) {
    EXPECT_NE(std::string(e.what()).find("<include file=\"parts/missing.xml\">: cannot read"), std::string::npos) << e.what();
  }
  fs::remove_all(dir);
}

// The sites, the sensors and the disabled floor-step box change nothing MuJoCo simulates: the
// model as its file has it and the model with the sensors, stepped alike from the same state (the
// robot collapsing onto the floor, every default contact of the file on, MuJoCo's own mj_step,
// which evaluates the sensors), stay equal bit for bit.
TEST(RobotSensors, AddNoMassAndLeaveThePhysicsBitForBit) {
  for (const auto& model : {test::shipped_robot(), humanoid()}) {
    std::array<char, 1024> error{};
    mjModel* raw = mj_loadXML(model->settings().model.string().c_str(), nullptr, error.data(), 1024);
    ASSERT_NE(raw, nullptr) << error.data();
    const mjModel* with = model->mj();
    ASSERT_EQ(raw->nbody, with->nbody);
    ASSERT_EQ(raw->nv, with->nv);
    EXPECT_EQ(with->ngeom, raw->ngeom + 1);
    EXPECT_EQ(with->nsite, raw->nsite + 3);
    EXPECT_EQ(with->nsensor, raw->nsensor + 6);
    for (int b = 0; b < raw->nbody; ++b) {
      EXPECT_EQ(raw->body_mass[b], with->body_mass[b]) << b;
      for (int k = 0; k < 3; ++k) EXPECT_EQ(raw->body_inertia[3 * b + k], with->body_inertia[3 * b + k]) << b;
    }
    EXPECT_EQ(raw->stat.meaninertia, with->stat.meaninertia);
    mjData* a = mj_makeData(raw);
    mjData* b = mj_makeData(with);
    for (int k = 0; k < 1500; ++k) {
      mj_step(raw, a);
      mj_step(with, b);
    }
    EXPECT_GT(b->ncon, 0) << "the robot lies on the floor";
    EXPECT_EQ(std::memcmp(a->qpos, b->qpos, sizeof(mjtNum) * static_cast<std::size_t>(raw->nq)), 0);
    EXPECT_EQ(std::memcmp(a->qvel, b->qvel, sizeof(mjtNum) * static_cast<std::size_t>(raw->nv)), 0);
    mj_deleteData(a);
    mj_deleteData(b);
    mj_deleteModel(raw);
  }
}

// Evaluating the sensors (mjDSBL_SENSOR off or on in the driver's own model copy) changes no
// sample of the forward walk driven in playback: sim.csv's columns before the sensors came.
TEST(RobotSensors, EvaluatingThemLeavesTheDriveBitForBit) {
  const auto model = test::shipped_robot();
  const test::PlannedScenario walk = test::planned("walk-forward");
  SimulatedDrive with(model), without(model);
  const_cast<mjModel*>(without.robot.mj_model())->opt.disableflags |= mjDSBL_SENSOR;
  const DriveResult& a = with.drive.playback(walk.run.plans, DriveSettings{});
  const DriveResult& b = without.drive.playback(walk.run.plans, DriveSettings{});
  ASSERT_EQ(a.samples.size(), b.samples.size());
  ASSERT_EQ(a.end, DriveEnd::Completed);
  for (std::size_t k = 0; k < a.samples.size(); ++k) {
    const DriveSample &s = a.samples[k], &t = b.samples[k];
    ASSERT_EQ(s.com.position, t.com.position) << k;
    ASSERT_EQ(s.com.velocity, t.com.velocity) << k;
    ASSERT_EQ(s.zmp, t.zmp) << k;
    ASSERT_EQ(s.left_force, t.left_force) << k;
    ASSERT_EQ(s.base_orientation.coeffs(), t.base_orientation.coeffs()) << k;
    ASSERT_EQ(a.torques.col(static_cast<Eigen::Index>(k)), b.torques.col(static_cast<Eigen::Index>(k))) << k;
  }
  EXPECT_NE(a.samples.back().left_sensed_force, b.samples.back().left_sensed_force) << "the sensors were off";
}

struct Standing {
  double fz_sum_error = 0.0;     // max |sum of sensed fz + feet below the sensors - m g| / m g
  double foot_force_error = 0.0;  // max over feet |sensed fz + its foot's weight - true fz| [N]
  double cop_difference = 0.0;   // max |sensed ZMP - true ZMP| [m]
  double acceleration_error = 0.0;  // max |accelerometer - R^T (0, 0, g)| [m/s^2]
  double rate = 0.0;             // max |gyro| [rad/s]
  Eigen::Vector3d force_sum = Eigen::Vector3d::Zero();  // sensed, both feet, last step [N]
  // The same as means over the window (a robot that never quite comes to rest).
  double mean_fz_sum_error = 0.0, mean_foot_force_error = 0.0, mean_cop_difference = 0.0, mean_acceleration_error = 0.0;
  double true_fz_min = INFINITY, true_fz_max = 0.0;  // per foot, the window's range [N]
};

// The robot standing in the drive's first posture of a stay-only motion (settled 0.5 s, held
// 1.5 s), a horizontal trunk force from then on, compared over the last 0.5 s.
Standing stand(const std::shared_ptr<const RobotModel>& model, const Scenario& walk, const Eigen::Vector3d& push) {
  Scenario still = walk;
  StepCommand stay = walk.steps.back();
  stay.foot = StepFoot::Stay;
  stay.T = 0.5;
  stay.target = walk.initial.com.position;
  still.steps = {stay};
  const auto planner = default_registries().planners.create("bcr", planner_settings_for(*model));
  const auto workspace = planner->make_workspace();
  const PlanRun run = run_plan("bcr", *planner, *workspace, still);
  SimulatedDrive sim(model);
  EXPECT_EQ(sim.drive.playback(run.plans, DriveSettings{}).end, DriveEnd::Completed);
  MujocoRobot& robot = sim.robot;  // holding the last posture
  const double weight = model->total_mass() * model->gravity();
  const double feet = (foot_mass(*model, StepFoot::Left) + foot_mass(*model, StepFoot::Right)) * model->gravity();
  Standing s;
  robot.set_external_force(push);
  const int n = 500;
  double sum_z = 0.0;
  std::array<double, 2> foot_error{};
  Eigen::Vector2d cop = Eigen::Vector2d::Zero();
  Eigen::Vector3d acceleration = Eigen::Vector3d::Zero();
  for (int k = 1; k <= 1000 + n; ++k) {
    robot.step();
    if (k <= 1000) continue;
    const RobotMeasurement& m = robot.measurement();
    const Eigen::Vector3d sum = m.left.wrench.force + m.right.wrench.force;
    s.fz_sum_error = std::max(s.fz_sum_error, std::abs(sum.z() + feet - weight) / weight);
    sum_z += sum.z();
    for (StepFoot f : {StepFoot::Left, StepFoot::Right}) {
      const double below = foot_mass(*model, f) * model->gravity();
      const double e = m.foot(f).wrench.force.z() + below - m.foot(f).normal_force;
      s.foot_force_error = std::max(s.foot_force_error, std::abs(e));
      foot_error[f == StepFoot::Left ? 0 : 1] += e;
      s.true_fz_min = std::min(s.true_fz_min, m.foot(f).normal_force);
      s.true_fz_max = std::max(s.true_fz_max, m.foot(f).normal_force);
    }
    EXPECT_TRUE(m.zmp_defined && m.zmp_sensed_defined);
    s.cop_difference = std::max(s.cop_difference, (m.zmp_sensed - m.zmp).norm());
    cop += m.zmp_sensed - m.zmp;
    const Eigen::Vector3d up = m.base_orientation.conjugate() * Eigen::Vector3d(0.0, 0.0, model->gravity());
    s.acceleration_error = std::max(s.acceleration_error, (m.imu.accelerometer - up).norm());
    acceleration += m.imu.accelerometer - up;
    s.rate = std::max(s.rate, m.imu.gyro.norm());
    s.force_sum = sum;
  }
  s.mean_fz_sum_error = std::abs(sum_z / n + feet - weight) / weight;
  s.mean_foot_force_error = std::max(std::abs(foot_error[0]), std::abs(foot_error[1])) / n;
  s.mean_cop_difference = cop.norm() / n;
  s.mean_acceleration_error = acceleration.norm() / n;
  return s;
}

Scenario humanoid_walk() { return load_scenario(test::scenario_folder() / "mujoco-humanoid" / "walk-forward.yaml"); }

TEST(AnkleSensors, StandingTheyCarryTheWeightWithTheTrueContactForcesAndCentreOfPressure) {
  const auto model = test::shipped_robot();
  const Standing s = stand(model, test::shipped_scenario("walk-forward"), Eigen::Vector3d::Zero());
  std::cout << fmt::format("UT-mu2 standing: sum fz off the weight by {:.3g} %, per foot off the contact force by "
                           "{:.3g} N, sensed ZMP off the true one by {:.3g} mm\n",
                           100 * s.fz_sum_error, s.foot_force_error, 1e3 * s.cop_difference);
  // UT-mu2's foot link below the sensor is massless: the sensor passes the contact wrench through.
  // Stated tolerances: the weight within 0.1 % (the robot at rest); each foot's force within
  // 1e-6 N and the ZMP within 1e-6 m of the contacts' (rounding).
  EXPECT_LT(s.fz_sum_error, 1e-3);
  EXPECT_LT(s.foot_force_error, 1e-6);
  EXPECT_LT(s.cop_difference, 1e-6);
}

TEST(AnkleSensors, PushedTheFeetHoldThePushThroughFrictionAndTheSensorsSeeItWithTheRightSign) {
  const auto model = test::shipped_robot();
  const Eigen::Vector3d push(4.0, -3.0, 0.0);  // [N] on the trunk, held: the robot leans and stands
  const Standing s = stand(model, test::shipped_scenario("walk-forward"), push);
  std::cout << fmt::format("UT-mu2 pushed ({}, {}) N: sensed horizontal force ({:.3f}, {:.3f}) N; ZMP off {:.3g} mm\n",
                           push.x(), push.y(), s.force_sum.x(), s.force_sum.y(), 1e3 * s.cop_difference);
  // At rest the floor's friction balances the push: the sensed horizontal force is -push (within
  // 2 %: what is left of the lean's settling).
  EXPECT_NEAR(s.force_sum.x(), -push.x(), 0.02 * push.norm());
  EXPECT_NEAR(s.force_sum.y(), -push.y(), 0.02 * push.norm());
  EXPECT_LT(s.cop_difference, 1e-6);
}

// MuJoCo's humanoid never quite comes to rest: on its stiff position servos and soft contacts it
// rocks on its soles, each foot's contact force swinging between a few and ~400 N (mean 200 N) at a
// few hertz. Its feet (1.13 kg each below the sensors) accelerate with it: compared as means.
TEST(AnkleSensors, OnTheHumanoidTheyReadTheContactForceLessTheFootsWeight) {
  const auto model = humanoid();
  const Standing s = stand(model, humanoid_walk(), Eigen::Vector3d::Zero());
  const double feet = (foot_mass(*model, StepFoot::Left) + foot_mass(*model, StepFoot::Right)) * model->gravity();
  std::cout << fmt::format("humanoid standing (each foot's contact force {:.0f} to {:.0f} N): feet below the sensors "
                           "{:.2f} N of {:.1f} N; means: sum + feet off the weight by {:.3g} %, sensed fz + foot weight "
                           "off the contact force by {:.3g} N, sensed ZMP off the true one by {:.3g} mm (largest "
                           "single-step differences {:.1f} N, {:.1f} mm)\n",
                           s.true_fz_min, s.true_fz_max, feet, model->total_mass() * model->gravity(),
                           100 * s.mean_fz_sum_error, s.mean_foot_force_error, 1e3 * s.mean_cop_difference,
                           s.foot_force_error, 1e3 * s.cop_difference);
  // Stated tolerances, on the means over 0.5 s: the sum plus the feet is the weight within 0.5 %,
  // each foot's sensed force plus its weight its contact force within 1 N, the sensed ZMP the true
  // one within 5 mm (the feet's weight acts at their COMs, not at the centre of pressure).
  EXPECT_LT(s.mean_fz_sum_error, 5e-3);
  EXPECT_LT(s.mean_foot_force_error, 1.0);
  EXPECT_LT(s.mean_cop_difference, 0.005);
}

TEST(TrunkImu, AtRestReadsPlusGUpwardInTheTrunkFrameAndNoRotation) {
  const auto model = test::shipped_robot();
  const Standing s = stand(model, test::shipped_scenario("walk-forward"), Eigen::Vector3d::Zero());
  std::cout << fmt::format("UT-mu2 at rest: accelerometer off R^T (0, 0, g) by {:.3g} m/s^2, gyro {:.3g} rad/s\n",
                           s.acceleration_error, s.rate);
  // Stated tolerances: 0.05 m/s^2 (0.5 % of g) and 1 mrad/s: a robot at rest on stiff servos and
  // soft contacts still trembles a little (reached 0.016 m/s^2, 0.1 mrad/s).
  EXPECT_LT(s.acceleration_error, 0.05);
  EXPECT_LT(s.rate, 1e-3);
  // The rocking humanoid, on average (its trunk's vibration reaches 13 m/s^2; 0.5 s of it averages
  // to 0.16 m/s^2): within 0.3 m/s^2.
  const Standing h = stand(humanoid(), humanoid_walk(), Eigen::Vector3d::Zero());
  std::cout << fmt::format("humanoid: mean accelerometer off R^T (0, 0, g) by {:.3g} m/s^2 (largest {:.3g})\n",
                           h.mean_acceleration_error, h.acceleration_error);
  EXPECT_LT(h.mean_acceleration_error, 0.3);
}

// Walking, the sensed ZMP (what a stabiliser reads) follows the true one the metrics use.
TEST(SensedZmp, FollowsTheTrueCentreOfPressureOnTheForwardWalk) {
  const auto model = test::shipped_robot();
  const test::PlannedScenario walk = test::planned("walk-forward");
  SimulatedDrive sim(model);
  const DriveResult& r = sim.drive.playback(walk.run.plans, DriveSettings{});
  ASSERT_EQ(r.end, DriveEnd::Completed);
  const SensingMetrics m = measure_drive(*model, r, sim.robot.contact_threshold()).sensing;
  std::cout << fmt::format("walk-forward: sensed - true ZMP RMS {:.4f} mm, max {:.2f} mm; no sensed ZMP {:.0f} ms\n",
                           1e3 * m.zmp_difference_rms, 1e3 * m.zmp_difference_max, 1e3 * m.zmp_sensed_undefined_time);
  // UT-mu2's feet are massless below the sensors: the sensed wrench is the contacts'. They differ
  // only where a foot carries less than the contact threshold, which the sensed ZMP leaves out and
  // the true one counts (touchdowns and lift-offs). Reached: RMS 0.07 mm, max 2.4 mm.
  EXPECT_LT(m.zmp_difference_rms, 2e-4);
  EXPECT_LT(m.zmp_difference_max, 5e-3);
}

TEST(SensedZmp, OnTheHumanoidDiffersByWhatItsFeetWeighAndAccelerate) {
  const auto model = humanoid();
  SimulatedDrive sim(model);
  const Scenario scenario = humanoid_walk();
  const auto planner = default_registries().planners.create("bcr", planner_settings_for(*model));
  const auto workspace = planner->make_workspace();
  // Online: it walks its scenario (played back it falls at 2.3 s).
  const DriveResult& r = sim.drive.online(*planner, *workspace, scenario.initial, scenario.steps, DriveSettings{});
  ASSERT_EQ(r.end, DriveEnd::Completed);
  const SensingMetrics m = measure_drive(*model, r, sim.robot.contact_threshold()).sensing;
  std::cout << fmt::format("humanoid walk-forward online: sensed - true ZMP RMS {:.2f} mm, max {:.1f} mm\n",
                           1e3 * m.zmp_difference_rms, 1e3 * m.zmp_difference_max);
  // Its feet (1.13 kg each below the sensors) swing and land: their weight and inertia move the
  // sensed ZMP off the contacts' centre of pressure, most where a foot strikes the floor (the
  // sensor sees the impact through the foot's inertia, a few milliseconds later) or bounces off it
  // (the leg accelerates the foot back: the sensor reads tens of newtons the floor does not carry).
  // Stated bound: RMS 40 mm (reached 27 mm); the largest differences, up to metres in single
  // samples, are those impacts.
  EXPECT_GT(m.zmp_difference_rms, 1e-3) << "the feet weigh: the two differ";
  EXPECT_LT(m.zmp_difference_rms, 0.04);
}

// The latency delays the readings by exactly that time (a whole number of periods here: no
// interpolation), the noise has its standard deviation, the bias shifts the IMU; the physics and
// the true contact forces stay as they were.
TEST(SensorPerturbation, LatencyNoiseAndBiasActOnTheSensedValuesOnly) {
  const auto model = test::shipped_robot();
  const test::PlannedScenario walk = test::planned("walk-forward");
  SimulatedDrive clean(model), perturbed(model);
  ModelPerturbation p;
  p.sensors.latency = 0.003;
  perturbed.robot.perturb(p);
  const DriveResult& a = clean.drive.playback(walk.run.plans, DriveSettings{});
  const DriveResult& b = perturbed.drive.playback(walk.run.plans, DriveSettings{});
  ASSERT_EQ(a.samples.size(), b.samples.size());
  for (std::size_t k = 3; k < a.samples.size(); ++k) {
    ASSERT_EQ(a.samples[k].com.position, b.samples[k].com.position);
    ASSERT_EQ(a.samples[k].left_force, b.samples[k].left_force);
    ASSERT_NEAR(b.samples[k].left_sensed_force, a.samples[k - 3].left_sensed_force, 1e-9) << k;
    ASSERT_NEAR(b.samples[k].zmp_sensed.x(), a.samples[k - 3].zmp_sensed.x(), 1e-9) << k;
  }

  p = {};
  p.sensors.force_sd = 2.0;
  p.sensors.gyro_sd = 0.01;
  p.sensors.accelerometer_bias = {0.1, -0.2, 0.3};
  p.sensors.noise_seed = 11;
  MujocoRobot robot(model), reference(model);
  robot.perturb(p);
  robot.reset(test::nominal_on_floor(model));
  reference.reset(test::nominal_on_floor(model));
  double force2 = 0.0, gyro2 = 0.0;
  Eigen::Vector3d bias = Eigen::Vector3d::Zero();
  const int n = 2000;
  for (int k = 0; k < n; ++k) {
    robot.step();
    reference.step();
    const RobotMeasurement &m = robot.measurement(), &truth = reference.measurement();
    ASSERT_EQ(m.left.normal_force, truth.left.normal_force) << "the contacts are not perturbed";
    force2 += (m.left.wrench.force - truth.left.wrench.force).squaredNorm();
    gyro2 += (m.imu.gyro - truth.imu.gyro).squaredNorm();
    bias += m.imu.accelerometer - truth.imu.accelerometer;
  }
  // 6000 draws each: the sample sd within 5 % of the stated one (beyond 5 sd of its estimate).
  EXPECT_NEAR(std::sqrt(force2 / (3 * n)), 2.0, 0.1);
  EXPECT_NEAR(std::sqrt(gyro2 / (3 * n)), 0.01, 5e-4);
  EXPECT_LT((bias / n - p.sensors.accelerometer_bias).norm(), 1e-9);
}

TEST(SensorPerturbation, OutOfRangeIsRefusedAndTheRobotLeftNominal) {
  const auto model = test::shipped_robot();
  MujocoRobot robot(model);
  const auto refused = [&](const ModelPerturbation& p, const std::string& what) {
    try {
      robot.perturb(p);
      ADD_FAILURE() << what;
    } catch (const std::invalid_argument& e) {
      EXPECT_NE(std::string(e.what()).find(what), std::string::npos) << e.what();
    }
    EXPECT_EQ(robot.perturbation().sensors.latency, 0.0);
  };
  ModelPerturbation p;
  p.sensors.latency = 0.06;
  refused(p, "sensors.latency: must be in [0, 0.05]");
  p = {};
  p.sensors.force_sd = -1.0;
  refused(p, "sensors.force_sd: must be >= 0");
  p = {};
  p.sensors.gyro_bias.x() = NAN;
  refused(p, "IMU biases must be finite");
  p = {};
  p.floor_tilt = 0.6;
  refused(p, "floor_tilt: must be below 0.5 rad");
  p = {};
  p.floor_step = FloorStep{{0.1, 0.0}, {0.0, 0.1}, 0.01};
  refused(p, "floor_step: needs a height > 0 and min < max");
}

}  // namespace
}  // namespace pedilab

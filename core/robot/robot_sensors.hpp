#pragma once
// The sensors every robot gets from the robot layer, whatever its MJCF or URDF says: a six-axis
// force/torque sensor at each ankle and an IMU (gyro, accelerometer) on the trunk, plus one
// disabled box on the floor that a floor-step perturbation places (core/driver). MuJoCo 2.2 has no
// model-editing API, so they go into the model's XML before it is compiled: its <include>s are
// expanded (paths relative to the main file's folder, as MuJoCo resolves them), the sites and the
// <sensor> block are added, and MuJoCo compiles the text from its virtual file system under the
// model file's own path, so meshes, textures and assets resolve exactly as from the file.
//
// Placement (named pedilab_*; group 5, not drawn; sites and sensors have no mass, so the physics is
// the model's, bit for bit):
//   pedilab_{left,right}_ankle  a site at the foot body's origin, in its frame (x forward, z up
//                               with the sole flat): the ankle force/torque sensor. Its height
//                               above the sole is d = -sole.z of robot.yaml (UT-mu2: 0, the foot
//                               frame is on the sole; MuJoCo's humanoid: 0.027 m).
//   pedilab_trunk_imu           a site at the trunk body's origin, in the trunk frame.
// MuJoCo's <force>/<torque> at a site give the wrench the site's body receives from its parent
// body (the ankle link), in the site frame, the torque about the site: the negative of what the
// foot transmits upwards. The foot's own mass below the sensor is part of what it measures. A
// model's own sensors, if any, are kept and not read (their placement is the model's business).

#include <array>
#include <filesystem>
#include <string>

#include <mujoco/mujoco.h>

#include "core/config/robot_settings.hpp"
#include "core/planning/state.hpp"

namespace pedilab {

struct RobotSensors {
  struct ForceTorque {
    int site = -1;
    int force = -1;   // address in mjData::sensordata (3 values, site frame)
    int torque = -1;  // (3 values, site frame, about the site)
  };
  std::array<ForceTorque, 2> feet;  // [left, right]
  int imu_site = -1;
  int gyro = -1;                    // [rad/s], site (trunk) frame
  int accelerometer = -1;           // [m/s^2], site frame, +g upward at rest
  int floor_step_geom = -1;         // the world body's box for a floor-step perturbation

  const ForceTorque& foot(StepFoot f) const { return feet[f == StepFoot::Left ? 0 : 1]; }
};

// `mjcf` (the text of settings.model, or made from it) with the sites, sensors and floor-step box
// added. Throws ConfigError "robot.yaml:line: feet.left.body: no body 'X' in model.xml" when the
// trunk or a foot has no <body> element (its site cannot be placed), or the text is not XML.
std::string with_robot_sensors(const std::string& mjcf, const RobotSettings& settings);

// The MJCF settings.model names, its <include>s expanded, with_robot_sensors() applied. Throws
// ConfigError for an unreadable file or include.
std::string mjcf_with_robot_sensors(const RobotSettings& settings);

// Compiles `mjcf` as if it were the file `path` (its folder resolves includes, meshes and
// assets); the caller owns the model. Throws ConfigError naming robot.yaml's `model`.
mjModel* compile_mjcf_at(const std::string& mjcf, const std::filesystem::path& path, const RobotSettings& settings);

// The sensors' addresses in a model compiled from with_robot_sensors()'s text. Throws ConfigError
// if one is missing or not on the body it belongs to.
RobotSensors find_robot_sensors(const mjModel* m, int trunk_body, int left_foot_body, int right_foot_body,
                                const RobotSettings& settings);

}  // namespace pedilab

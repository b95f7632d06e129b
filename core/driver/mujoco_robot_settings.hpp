#pragma once
// Settings of the simulated robot (MujocoRobot): what it runs with (servo gains, sole friction,
// contact softness, physics step), each with where it came from, and the simulation's guards,
// which are the same for every robot. mujoco_robot_settings_for() is the one way to get them for a
// robot (core/driver/driver_defaults.hpp): robot.yaml's `driver:` where it gives a setting, else the
// model's, else pedilab's stated default; nothing here defaults to a particular robot's values.

#include <string>
#include <string_view>
#include <vector>

#include "core/robot/robot_model.hpp"

namespace pedilab {

enum class SettingSource : unsigned char { Model, RobotYaml, PedilabDefault };
const char* to_string(SettingSource source);  // "model", "robot.yaml", "pedilab default"

// The gains the driver's PD runs a torque-motor joint with (before the stability reduction).
struct MotorGains {
  std::string joint;
  ServoGains gains;
  SettingSource source = SettingSource::RobotYaml;  // robot.yaml's, or derived from the model (pedilab default)
};

// Where each setting of MujocoRobotSettings came from (a position servo's gains: always the model).
struct DriverSettingSources {
  SettingSource friction = SettingSource::RobotYaml;
  SettingSource torsional_friction = SettingSource::RobotYaml;
  SettingSource contact = SettingSource::RobotYaml;  // contact_time_constant and contact_damping_ratio
  SettingSource timestep = SettingSource::RobotYaml;
  SettingSource substeps = SettingSource::RobotYaml;
};

struct MujocoRobotSettings {
  // The robot's. Default-constructed (zeros), a MujocoRobot refuses them.
  double friction = 0.0;               // sliding friction of the soles (and the floor)
  double torsional_friction = 0.0;     // [m] resists a sole spinning about its normal (0: none, condim 3)
  double contact_time_constant = 0.0;  // [s] MuJoCo solref[0] of the sole-floor contacts
  double contact_damping_ratio = 1.0;  // MuJoCo solref[1]
  double timestep = 0.0;               // physics step [s]; the servos run at this rate
  int substeps = 0;                    // physics steps per control period
  // Every torque-motor joint's gains (a position servo runs on the model's own; a motor joint
  // missing here is refused).
  std::vector<MotorGains> motor_gains;
  DriverSettingSources sources;
  // Why a setting is not the model's (e.g. its timestep replaced): one line each, for stderr and
  // metrics.json.
  std::vector<std::string> notes;

  // A servo computed once per physics step is stable only while h^2 kp / I + 2 h kd / I < 4 (I the
  // joint's inertia, h the timestep). Joints moving light links (wrists, the ankles of a swinging
  // foot) would violate that: both their gains are scaled down to reach this share of the limit,
  // with I the joint's smallest inertia, the free-floating robot's (the diagonal of its mass
  // matrix at the nominal posture).
  double stability_share = 0.5;
  // A sole (or the floor as a whole) carrying less than this share of the robot's weight counts
  // as unloaded: no ZMP, not in contact for the slip measure.
  double contact_threshold_share = 0.02;
  // |velocity| beyond this in any coordinate [rad/s or m/s] is a diverging simulation.
  double max_speed = 1e3;
  // The longest joint-reference latency a perturbation may ask for [s]: it sizes the reference
  // history once, at construction.
  double max_latency = 0.05;

  double control_period() const { return timestep * substeps; }
  // The gains of torque-motor joint `joint`, nullptr if none are given.
  const MotorGains* gains_of(std::string_view joint) const;
};

// The robot's settings: robot.yaml's `driver:` keys, else the model's, else pedilab's defaults
// (driver_defaults.hpp), with the simulation's default guards. Throws ConfigError naming robot.yaml's
// key (or the model) for settings that contradict the model or each other.
MujocoRobotSettings mujoco_robot_settings_for(const RobotModel& model);

}  // namespace pedilab

#pragma once
// The per-robot settings file (robot.yaml): what the model cannot say. Which MJCF or URDF, which bodies
// are the trunk and the feet, the sole rectangles, the nominal posture and the joints the IK holds;
// optionally a torque rating for joints without a limit of their own and, under `driver:`, settings
// that override what a robot driver takes from the model or from pedilab's defaults (servo gains,
// the soles' contact, the physics step: core/driver/mujoco_robot_settings.hpp).

#include <filesystem>
#include <map>
#include <optional>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include <Eigen/Core>

#include "core/config/yaml_reader.hpp"
#include "core/geometry/support_region.hpp"
#include "core/planning/state.hpp"

namespace pedilab {

// The sole rectangle in the foot frame; z is the height of the sole's bottom in that frame.
struct SoleRectangle {
  Range x;
  Range y;
  double z = 0.0;

  Eigen::Vector3d centre() const { return {0.5 * (x.lower + x.upper), 0.5 * (y.lower + y.upper), z}; }
  SoleGeometry geometry() const { return {x.upper - x.lower, y.upper - y.lower}; }
};

struct FootSettings {
  std::string body;
  SoleRectangle sole;
};

// The driver's servo gains for a joint driven by a torque motor: tau = kp (q_ref - q) + kd (qd_ref -
// qd). A joint with a position servo in the MJCF runs on the actuator's own gains, and robot.yaml
// may not give it any (core/driver/joint_servo.hpp). A motor joint without gains here gets gains
// derived from the model (core/driver/driver_defaults.hpp).
struct ServoGains {
  double kp = 0.0;  // [N m/rad]
  double kd = 0.0;  // [N m s/rad]
};

// robot.yaml `driver:` (the section and every key optional): what the robot driver (core/driver)
// takes from here instead of from the model or pedilab's defaults: its joint servos' gains and, in
// simulation, the soles' contact with the floor and the physics step. Empty: not given.
struct RobotDriverSettings {
  std::optional<ServoGains> servo;                               // every motor joint's, unless overridden
  std::vector<std::pair<std::string, ServoGains>> joint_servos;  // joint name -> its own gains
  std::optional<double> friction;               // sliding friction of the soles on the floor
  std::optional<double> torsional_friction;     // [m] resists a sole spinning about its normal (0: none)
  std::optional<double> contact_time_constant;  // [s] softness of the sole-floor contacts (critically damped)
  std::optional<double> timestep;               // physics step [s]; the servos run at this rate
  std::optional<int> substeps;                  // physics steps per control period

  // The gains of `joint`: its override, else the default; nullptr if neither is given.
  const ServoGains* gains_of(std::string_view joint) const;
  // Whether robot.yaml names `joint` in joint_servos.
  bool overrides(std::string_view joint) const;
};

// robot.yaml `stabiliser: {kind: NAME, options: {key: value, ...}}` (optional): the robot's default
// balance stabiliser and its gains, as written. The name and each option are checked against the
// stabiliser registry where a drive is configured (experiments/registry/stabiliser_options.hpp),
// whose messages name the keys' lines (locations "stabiliser.kind", "stabiliser.options.KEY").
struct RobotStabiliserSettings {
  std::string kind;
  std::vector<std::pair<std::string, std::string>> options;  // key (nested maps joined by '.') -> value as written
};

// Where a key's value was read: its file and line.
struct SettingLocation {
  std::filesystem::path file;
  int line = 0;
};

struct RobotSettings {
  std::filesystem::path file;   // the robot.yaml it was read from
  std::filesystem::path base;   // the settings file `file` extends (`extends:`), empty if none
  std::filesystem::path model;  // the MJCF or URDF, resolved against the folder of the file naming it
  std::string trunk;
  FootSettings left;
  FootSettings right;
  // [N m]: the torque limit of a joint whose actuator gives none (core/robot/robot_model.hpp).
  std::optional<double> rated_torque;
  std::vector<std::pair<std::string, double>> nominal_posture;  // joint name -> angle [rad]
  std::vector<std::string> held_joints;                        // kept at the nominal posture by IK
  // [rad] (robot.yaml `trunk_yield_deg`): how far the IK may turn the trunk away from its target
  // where the legs cannot otherwise reach the COM and feet targets (a joint at its limit); 0: the
  // trunk is held like every other task (core/whole_body/whole_body_ik.hpp).
  double trunk_yield = 0.0;
  // [m] (robot.yaml `narrowest_stance`): the smallest lateral distance of the sole centres the
  // robot walks on; a planner or stepping layer that chooses landings keeps to it (mpc-herdt,
  // capture-point). None: the soles' width, soles side by side (what the legs alone allow).
  std::optional<double> narrowest_stance;
  RobotDriverSettings driver;
  std::optional<RobotStabiliserSettings> stabiliser;  // none: the robot names no stabiliser (none drives it)
  std::map<std::string, SettingLocation> locations;  // key as written (e.g. "feet.left.body") -> where

  const FootSettings& foot(StepFoot f) const { return f == StepFoot::Left ? left : right; }
  // The sole the planners and the metrics take for both feet: the left one's rectangle.
  SoleGeometry sole_geometry() const { return left.sole.geometry(); }
  // "file:line: key" for messages about a value read from `key`.
  std::string where(const std::string& key) const;
};

// Reads and checks robot.yaml. Unknown and missing keys, wrong types and out-of-range values are
// refused with ConfigError "file:line: key: reason", as every settings file of the project.
// A file with `extends: other.yaml` is that file's robot with its own `model:` (the only other key
// it may give), e.g. the same robot from a URDF; one level only.
RobotSettings load_robot_settings(const std::filesystem::path& file);

}  // namespace pedilab

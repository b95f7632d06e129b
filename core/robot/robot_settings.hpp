#pragma once
// The per-robot settings file (robot.yaml): which MJCF, which bodies are the trunk and the feet,
// the sole rectangles, the nominal posture, the joints the IK holds and the rated torque.

#include <filesystem>
#include <map>
#include <string>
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

struct RobotSettings {
  std::filesystem::path file;   // the robot.yaml it was read from
  std::filesystem::path model;  // the MJCF, resolved against the folder of `file`
  std::string trunk;
  FootSettings left;
  FootSettings right;
  double rated_torque = 0.0;                                   // [N m], every joint
  std::vector<std::pair<std::string, double>> nominal_posture;  // joint name -> angle [rad]
  std::vector<std::string> held_joints;                        // kept at the nominal posture by IK
  std::map<std::string, int> lines;  // key as written (e.g. "feet.left.body") -> its line in `file`

  const FootSettings& foot(StepFoot f) const { return f == StepFoot::Left ? left : right; }
  // "file:line: key" for messages about a value read from `key`.
  std::string where(const std::string& key) const;
};

// Reads and checks robot.yaml. Unknown and missing keys, wrong types and out-of-range values are
// refused with ConfigError "file:line: key: reason", as every settings file of the project.
RobotSettings load_robot_settings(const std::filesystem::path& file);

}  // namespace pedilab

#pragma once
// The runner's and the CLI's one seam to the robot layer (pedilab_robot: the MuJoCo model,
// whole-body IK, inverse dynamics, the driver; reports/render). A build without MuJoCo
// (PEDILAB_WITH_MUJOCO=OFF) links robot_layer_unavailable.cpp in place of robot_layer.cpp: the
// stages built on the layer stay known by name, `pedilab drive`, `plan --whole-body` and the render
// options are refused (exit 2) and an experiment skips what needs the layer, each with the reason.

#include <filesystem>
#include <map>
#include <memory>
#include <string>
#include <vector>

#include "core/config/robot_settings.hpp"
#include "core/planning/settings.hpp"
#include "experiments/registry/stabiliser_options.hpp"
#include "experiments/run/figures/figure_registry.hpp"
#include "experiments/run/stage.hpp"

namespace pedilab {

class RobotModel;

// Why this build has no robot layer ("built with PEDILAB_WITH_MUJOCO=OFF (needs MuJoCo, ...)");
// nullptr when it has one.
const char* robot_layer_unbuilt_reason();
// Throws ConfigError "`what`: not in this build: <reason>" when this build has no robot layer.
void require_robot_layer(const std::string& what);

// MuJoCo's version (the library's own), or nullptr without the robot layer.
const char* mujoco_version();

// The robot of a command or an experiment: its robot.yaml, and with the robot layer its model
// (MJCF or URDF, checked against the settings). The planner settings are the model's (its
// gravity) when there is one, else robot.yaml's (standard gravity).
struct LoadedRobot {
  RobotSettings settings;
  std::shared_ptr<const RobotModel> model;  // nullptr without the robot layer
  PlannerSettings planner;
  // What the model reads besides its own file (RobotModel::model_files): included MJCF, meshes,
  // textures, a URDF's resolved meshes. Empty without the layer.
  std::vector<std::filesystem::path> model_files;
  std::vector<std::string> notes;  // one line each (RobotModel::notes), for stderr
};
// A URDF's package:// meshes are looked up in `package_path`, then PEDILAB_PACKAGE_PATH. Throws
// ConfigError naming the file and key (also for a `stabiliser:` that names an unknown stabiliser
// or option: experiments/registry/stabiliser_options.hpp).
LoadedRobot load_robot(const std::filesystem::path& robot_yaml, const std::vector<std::filesystem::path>& package_path = {});

// A resolved stabiliser made for the robot: its StabiliserSettings read off the simulated model
// (core/driver/stabiliser_settings_for.hpp). Throws ConfigError naming the robot file and key.
// Without the layer nothing drives the robot, and nothing calls it.
std::unique_ptr<const Stabiliser> build_stabiliser(const ResolvedStabiliser& resolved,
                                                   const std::shared_ptr<const RobotModel>& model);

// The whole-body, drive, drive-online and tick stages; without the layer, their names as unavailable.
void add_robot_stages(StageRegistry& stages);

}  // namespace pedilab

// The robot layer of this build (PEDILAB_WITH_MUJOCO=ON): what the runner and the CLI build on it.
#include "experiments/robot/robot_layer.hpp"

#include <mujoco/mujoco.h>

#include "core/driver/drivable_check.hpp"
#include "core/robot/model_planner_settings.hpp"
#include "core/config/robot_problems.hpp"
#include "experiments/drive/stabiliser_choice.hpp"
#include "experiments/registry/default_registries.hpp"
#include "experiments/registry/stabiliser_options.hpp"
#include "experiments/run/stages/drive_stage.hpp"
#include "experiments/run/stages/tick_stage.hpp"
#include "experiments/run/stages/whole_body_stage.hpp"

namespace pedilab {

const char* robot_layer_unbuilt_reason() { return nullptr; }

void require_robot_layer(const std::string&) {}

const char* mujoco_version() { return mj_versionString(); }

LoadedRobot load_robot(const std::filesystem::path& robot_yaml, const std::vector<std::filesystem::path>& package_path) {
  LoadedRobot robot;
  robot.model = RobotModel::load(robot_yaml, package_path);  // RobotRefused: every problem of the model
  RobotProblems problems;
  check_drivable(*robot.model, problems);  // every problem of driving it, before any work
  problems.refuse_if_any();
  robot.settings = robot.model->settings();
  check_robot_stabiliser(robot.settings, default_registries());
  robot.planner = planner_settings_for(*robot.model);
  const auto model_file = std::filesystem::absolute(robot.settings.model).lexically_normal();
  for (const std::filesystem::path& file : robot.model->model_files()) {
    if (file != model_file) robot.model_files.push_back(file);
  }
  robot.notes.assign(robot.model->notes().begin(), robot.model->notes().end());
  return robot;
}

std::unique_ptr<const Stabiliser> build_stabiliser(const ResolvedStabiliser& resolved,
                                                   const std::shared_ptr<const RobotModel>& model) {
  const MujocoRobot robot(model);
  return make_stabiliser(resolved, robot);
}

void add_robot_stages(StageRegistry& r) {
  r.add("whole-body", "IK of the plan on the robot and the inverse-dynamics ZMP and torque check",
        [](const StageSettings& s) -> std::unique_ptr<const Stage> { return std::make_unique<WholeBodyStage>(s); });
  r.add("drive", "the plan played back on the simulated robot (MuJoCo): fall, measured ZMP and COM errors",
        [](const StageSettings& s) -> std::unique_ptr<const Stage> {
          return std::make_unique<DriveStage>(s, DriveMode::Playback);
        });
  r.add("drive-online", "each interval replanned on the simulated robot from the measured state (drive_online.*)",
        [](const StageSettings& s) -> std::unique_ptr<const Stage> {
          return std::make_unique<DriveStage>(s, DriveMode::Online);
        });
  r.add("tick", "the online control loop's latency per 1 ms tick, planning at the boundary and ahead (tick.*)",
        [](const StageSettings& s) -> std::unique_ptr<const Stage> { return std::make_unique<TickStage>(s); });
}

}  // namespace pedilab

#pragma once
// The step `pedilab plan` and `pedilab drive` share before each does its own part: the scenario
// and the robot loaded, the chosen planner configured for that robot, the scenario planned.

#include <filesystem>
#include <memory>
#include <string>
#include <vector>

#include "experiments/plan/plan_runner.hpp"
#include "experiments/plan/planner_choice.hpp"
#include "experiments/scenario/scenario.hpp"

namespace pedilab {

class RobotModel;

struct ScenarioPlan {
  Scenario scenario;
  std::shared_ptr<const RobotModel> robot;  // nullptr without the robot layer (PEDILAB_WITH_MUJOCO=OFF)
  PlannerSettings settings;  // the robot's (load_robot)
  std::vector<std::string> robot_notes;  // what loading the robot noted (dropped meshes), one line each
  ConfiguredPlanner configured;
  std::unique_ptr<PlannerWorkspace> workspace;  // the planner's, warm: drives replan with it
  PlanRun run;
};

// `robot_file` empty: the default robot; `package_path`: where a URDF robot's package:// meshes
// are looked up first (load_robot). Throws ConfigError naming the file (or flag) and key for a
// bad scenario, robot or planner choice, and for a scenario the planner cannot accept.
ScenarioPlan plan_scenario_file(const std::filesystem::path& scenario_file, const std::filesystem::path& robot_file,
                                const PlannerChoice& choice, const std::vector<std::filesystem::path>& package_path = {});
// The same for a scenario already loaded; `source` names it in messages (its file).
ScenarioPlan plan_scenario(Scenario scenario, const std::string& source, const std::filesystem::path& robot_file,
                           const PlannerChoice& choice, const std::vector<std::filesystem::path>& package_path = {});

}  // namespace pedilab

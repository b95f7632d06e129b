#include "experiments/plan/scenario_plan.hpp"

#include <fmt/format.h>

#include "core/config/robot_problems.hpp"
#include "core/config/yaml_reader.hpp"
#include "experiments/registry/default_registries.hpp"
#include "experiments/robot/default_robot.hpp"
#include "experiments/robot/robot_layer.hpp"

namespace pedilab {

ScenarioPlan plan_scenario_file(const std::filesystem::path& scenario_file, const std::filesystem::path& robot_file,
                                const PlannerChoice& choice, const std::vector<std::filesystem::path>& package_path) {
  return plan_scenario(load_scenario(scenario_file), scenario_file.string(), robot_file, choice, package_path);
}

ScenarioPlan plan_scenario(Scenario scenario, const std::string& source, const std::filesystem::path& robot_file,
                           const PlannerChoice& choice, const std::vector<std::filesystem::path>& package_path) {
  ScenarioPlan p;
  p.scenario = std::move(scenario);
  try {
    LoadedRobot robot = load_robot(robot_file.empty() ? default_robot_settings_path() : robot_file, package_path);
    p.robot = std::move(robot.model);
    p.settings = robot.planner;
    p.robot_notes = std::move(robot.notes);
  } catch (const ConfigError& e) {  // a refused robot keeps its line per problem
    rethrow_prefixed(e, "--robot: ");
  }
  p.configured = configure_planner(choice, p.settings, default_registries());
  p.workspace = p.configured.planner->make_workspace();
  try {
    p.run = run_plan(choice.name, *p.configured.planner, *p.workspace, p.scenario);
  } catch (const InvalidCommand& e) {  // the scenario asks for what the planner cannot do
    throw ConfigError(fmt::format("{}: {}", source, e.what()));
  }
  return p;
}

}  // namespace pedilab

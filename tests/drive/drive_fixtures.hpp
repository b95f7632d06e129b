#pragma once
// Shared inputs of the drive tests: a shipped scenario planned by a registered planner (with the
// shipped robot's settings), and the nominal posture standing on the floor.

#include <memory>
#include <string>

#include "core/robot/robot_data.hpp"
#include "core/robot/robot_model.hpp"
#include "experiments/plan/plan_runner.hpp"
#include "experiments/registry/default_registries.hpp"
#include "tests/support/shipped_robot.hpp"
#include "tests/support/scenarios.hpp"

namespace pedilab::test {

struct PlannedScenario {
  Scenario scenario;
  std::unique_ptr<const Planner> planner;
  std::unique_ptr<PlannerWorkspace> workspace;
  PlanRun run;
};

inline PlannedScenario planned(const std::string& scenario, const std::string& planner = "bcr") {
  PlannedScenario p;
  p.scenario = shipped_scenario(scenario);
  p.planner = default_registries().planners.create(planner, test::robot_planner_settings());
  p.workspace = p.planner->make_workspace();
  p.run = run_plan(planner, *p.planner, *p.workspace, p.scenario);
  return p;
}

// The nominal posture (robot.yaml) with the base lowered until the lower sole bottom is at z = 0.
inline Eigen::VectorXd nominal_on_floor(const std::shared_ptr<const RobotModel>& model) {
  Eigen::VectorXd q = model->nominal_configuration();
  RobotData data(model);
  data.qpos() = q;
  data.update_kinematics();
  q(model->base_qpos() + 2) -=
      std::min(data.sole_centre(StepFoot::Left).z(), data.sole_centre(StepFoot::Right).z());
  return q;
}

}  // namespace pedilab::test

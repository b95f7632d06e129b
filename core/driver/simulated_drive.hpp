#pragma once
// A simulated robot with the drive loop on it: what one thread needs to drive planned motions in
// MuJoCo. The robot model is shared read-only; everything else is this instance's. The robot runs
// with the robot's own driver settings (robot.yaml `driver:`) unless a test gives others.

#include <memory>

#include "core/driver/drive.hpp"
#include "core/driver/mujoco_robot.hpp"

namespace pedilab {

struct SimulatedDrive {
  explicit SimulatedDrive(std::shared_ptr<const RobotModel> model) : robot(model), drive(model, robot) {}
  SimulatedDrive(std::shared_ptr<const RobotModel> model, const MujocoRobotSettings& settings)
      : robot(model, settings), drive(model, robot) {}
  SimulatedDrive(const SimulatedDrive&) = delete;
  SimulatedDrive& operator=(const SimulatedDrive&) = delete;

  MujocoRobot robot;  // perturb() it between drives for a trial's model perturbation
  Drive drive;
};

}  // namespace pedilab

#pragma once
// Settings of the simulated robot (MujocoRobot): the robot's own driver settings (robot.yaml
// `driver:`: servo gains, sole friction, contact softness, physics step) and the simulation's
// guards, which are the same for every robot. mujoco_robot_settings_for() is the one way to get
// them for a robot: nothing here defaults to a particular robot's values.

#include "core/robot/robot_model.hpp"

namespace pedilab {

struct MujocoRobotSettings {
  // The robot's: robot.yaml `driver:`. Default-constructed, a MujocoRobot refuses them.
  RobotDriverSettings driver;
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

  double control_period() const { return driver.timestep * driver.substeps; }
};

// The robot's driver settings (robot.yaml `driver:`) with the simulation's default guards.
MujocoRobotSettings mujoco_robot_settings_for(const RobotModel& model);

}  // namespace pedilab

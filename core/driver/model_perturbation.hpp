#pragma once
// A per-trial perturbation of the simulated robot: the values an experiment draws for one trial
// (from its seed; drawing them is the runner's business) and MujocoRobot::perturb applies to its
// own copy of the model (its sensors and the floor too), never to the shared RobotModel. Each
// field's default leaves the robot as the MJCF and robot.yaml describe it; a perturbation replaces
// the previous one, never adds to it.

#include <cstdint>
#include <optional>
#include <vector>

#include <Eigen/Core>

#include "core/robot/robot_model.hpp"

namespace pedilab {

// Errors of the sensed values only (the ankle force/torque sensors and the IMU): the truth the
// metrics use (the contact forces, their centre of pressure, the multibody COM) never sees them.
struct SensorPerturbation {
  // The sensors read what they would have read this long before [s] (linear between control
  // periods), at most MujocoRobotSettings::max_latency.
  double latency = 0.0;
  // Zero-mean Gaussian noise on every reading, independent per component and control period.
  double force_sd = 0.0;          // [N]
  double torque_sd = 0.0;         // [N m]
  double gyro_sd = 0.0;           // [rad/s]
  double accelerometer_sd = 0.0;  // [m/s^2]
  // Constant offsets of the IMU's readings, trunk frame.
  Eigen::Vector3d gyro_bias = Eigen::Vector3d::Zero();           // [rad/s]
  Eigen::Vector3d accelerometer_bias = Eigen::Vector3d::Zero();  // [m/s^2]
  std::uint64_t noise_seed = 0;  // the noise's sequence restarts from it at every reset
};

// A box on the floor, its top `height` above the floor plane, over the world rectangle
// [min, max] (x, y) [m]: a height step under one foot.
struct FloorStep {
  Eigen::Vector2d min = Eigen::Vector2d::Zero();
  Eigen::Vector2d max = Eigen::Vector2d::Zero();
  double height = 0.0;  // [m], > 0
};

struct ModelPerturbation {
  // Factor of each link's mass and rotational inertia (alike: the link's density scaled):
  // mass_scale[b - 1] scales MJCF body b, b = 1 .. nbody - 1 (perturbed_link_count() entries; the
  // world body 0 is not the robot's). Empty: every link as modelled.
  std::vector<double> mass_scale;
  // Offset of the trunk's COM in the trunk frame's horizontal plane (x forward, y left) [m].
  Eigen::Vector2d trunk_com_offset = Eigen::Vector2d::Zero();
  // Sliding friction of the soles on the floor; empty: the robot's (MujocoRobotSettings::friction).
  std::optional<double> friction;
  // Factor of every joint servo's kp and kd.
  double servo_gain_scale = 1.0;
  // The servos track the joint references commanded this long before [s], at most
  // MujocoRobotSettings::max_latency.
  double latency = 0.0;
  SensorPerturbation sensors;
  // The floor plane tilted by this angle [rad] about the horizontal axis through the floor's point
  // below the world origin, at `floor_tilt_axis` [rad] from +x toward +y (a positive tilt about
  // +x raises the floor at +y). The robot is set down on the tilted floor: its base moved up or down
  // until the lowest sole corner is on it.
  double floor_tilt = 0.0;
  double floor_tilt_axis = 0.0;
  std::optional<FloorStep> floor_step;  // empty: none
};

// The number of mass_scale entries for `model`: its links, the MJCF's bodies but the world.
inline int perturbed_link_count(const RobotModel& model) { return model.mj()->nbody - 1; }

}  // namespace pedilab

#pragma once
// What a driven trial's disturbances are drawn from: one push on the trunk, model and sensor
// errors and the floor, with the seed that makes trial i the same draw for every planner,
// stabiliser and stepping layer (common random numbers), and the estimator that measures the COM.
// Shared by the robustness trials (`robustness:`) and the drive stages' ensembles (`ensemble:`);
// both read these keys of their block alike:
//
//     seed: 7
//     estimator: simulator         # optional: simulator (truth) or kinematic (encoders + IMU)
//     push:                        # one push per trial, on the trunk
//       impulse: [0.0, 3.0]        # N s, uniform
//       duration: 0.1              # s (force = impulse / duration)
//       direction_deg: [0, 360]    # horizontal direction, uniform
//       time: [0.5, 0.9]           # share of the scenario's duration, uniform
//     perturb:                     # all optional; each drawn per trial
//       mass_scale: 0.1            # every link mass x U[1 - 0.1, 1 + 0.1] (inertia scaled alike)
//       trunk_com_offset: 0.005    # m, uniform in a horizontal disc
//       friction: [0.6, 1.0]       # floor-sole friction, uniform
//       servo_gain_scale: 0.2      # kp and kd x U[1 - 0.2, 1 + 0.2]
//       latency: [0.0, 0.002]      # s, delay of the joint references
//       com_noise: 0.001           # m, sd of the measured COM position given to online replanning
//       sensor_latency: [0, 0.005] # s, delay of the ankle force/torque sensors and the IMU, uniform
//       ft_noise: {force: 1.0, torque: 0.02}         # N, N m: sd per component and control period
//       imu_noise: {gyro: 0.002, accelerometer: 0.02}  # rad/s, m/s^2: likewise
//       imu_bias: {gyro: 0.0087, accelerometer: 0.05}  # rad/s, m/s^2: per axis U[-b, b], per trial
//       floor_tilt_deg: [0, 2]     # the floor tilted by U[range] deg about a horizontal axis at U[0, 360) deg
//       floor_step: [0.0, 0.005]   # m, a box of U[range] height under one foot's footholds (L or R, 1/2 each)
// The sensor keys act on the sensed values only (the estimator, the contact state, the sensed ZMP),
// never on the true centre of pressure the metrics use; the floor keys on the simulated world.
// A number where a range is allowed means a fixed value ([v, v]).

#include <optional>
#include <string>
#include <utility>

#include "core/config/yaml_reader.hpp"

namespace pedilab {

using UniformRange = std::pair<double, double>;  // lower <= upper

struct PushDistribution {
  UniformRange impulse{0.0, 0.0};        // [N s]
  double duration = 0.1;                 // [s]
  UniformRange direction_deg{0.0, 360.0};
  UniformRange time_share{0.5, 0.9};     // of the scenario's duration
};

struct PerturbationDistribution {
  double mass_scale = 0.0;               // half-width of the factor's range
  double trunk_com_offset = 0.0;         // [m] disc radius
  std::optional<UniformRange> friction;  // empty: the robot's own
  double servo_gain_scale = 0.0;         // half-width
  UniformRange latency{0.0, 0.0};        // [s]
  double com_noise = 0.0;                // [m] sd
  UniformRange sensor_latency{0.0, 0.0};  // [s]
  double force_noise = 0.0;               // [N] sd
  double torque_noise = 0.0;              // [N m] sd
  double gyro_noise = 0.0;                // [rad/s] sd
  double accelerometer_noise = 0.0;       // [m/s^2] sd
  double gyro_bias = 0.0;                 // [rad/s] half-width per axis
  double accelerometer_bias = 0.0;        // [m/s^2] half-width per axis
  UniformRange floor_tilt_deg{0.0, 0.0};  // [deg]
  UniformRange floor_step{0.0, 0.0};      // [m] height
};

struct TrialDistribution {
  unsigned seed = 0;
  std::string estimator = "simulator";
  PushDistribution push;
  PerturbationDistribution perturb;
};

// The keys above of `node` (the block at `path`, "robustness" or "ensemble"), into `d`; the
// caller checks the block's key set. Throws ConfigError naming the file, key and value.
void read_trial_distribution(const YamlReader& r, const YAML::Node& node, const std::string& path,
                             TrialDistribution& d);

}  // namespace pedilab

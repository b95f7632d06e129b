#pragma once
// One driven trial's disturbances (a robustness trial, an ensemble's), drawn from (seed, trial
// index) alone: every planner, scenario and mode meets the same push and the same model errors in
// trial i (paired trials, common random numbers), whatever the thread or rank that runs it.

#include <cstdint>
#include <vector>

#include <Eigen/Core>

#include "core/planning/state.hpp"
#include "experiments/run/trials/trial_distribution.hpp"

namespace pedilab {

struct TrialDraw {
  int trial = 0;
  double impulse = 0.0;        // [N s]
  double direction_deg = 0.0;  // horizontal, from +x toward +y
  double push_time_share = 0.0;
  double push_duration = 0.0;  // [s]
  std::vector<double> mass_scales;  // per link: MJCF body b is mass_scales[b - 1] (the world is not a link)
  Eigen::Vector2d trunk_com_offset = Eigen::Vector2d::Zero();  // [m]
  double friction = 0.0;       // 0: the robot's own
  double servo_gain_scale = 1.0;
  double latency = 0.0;        // [s]
  double com_noise = 0.0;      // [m] sd
  std::uint64_t noise_seed = 0;
  // Drawn after everything above, so that a trial's draws of those never depend on these.
  double sensor_latency = 0.0;  // [s]
  double force_noise = 0.0, torque_noise = 0.0, gyro_noise = 0.0, accelerometer_noise = 0.0;  // sd, as the spec
  Eigen::Vector3d gyro_bias = Eigen::Vector3d::Zero();           // [rad/s], trunk frame
  Eigen::Vector3d accelerometer_bias = Eigen::Vector3d::Zero();  // [m/s^2]
  std::uint64_t sensor_noise_seed = 0;
  double floor_tilt_deg = 0.0;
  double floor_tilt_axis_deg = 0.0;  // the tilt's horizontal axis, from +x toward +y
  double floor_step = 0.0;           // [m] height; 0: none
  StepFoot floor_step_foot = StepFoot::Left;  // whose footholds it lies under

  Eigen::Vector2d push_force() const;  // impulse / duration along the direction [N]
};

// `links`: the robot model's links (perturbed_link_count).
TrialDraw draw_trial(const TrialDistribution& distribution, int trial, int links);

}  // namespace pedilab

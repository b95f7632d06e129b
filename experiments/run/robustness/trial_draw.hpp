#pragma once
// One robustness trial's disturbances, drawn from (seed, trial index) alone: every planner,
// scenario and mode meets the same push and the same model errors in trial i (paired trials),
// whatever the thread or rank that runs it.

#include <cstdint>
#include <vector>

#include <Eigen/Core>

#include "experiments/run/robustness/robustness_spec.hpp"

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

  Eigen::Vector2d push_force() const;  // impulse / duration along the direction [N]
};

// `links`: the robot model's links (perturbed_link_count).
TrialDraw draw_trial(const RobustnessSpec& spec, int trial, int links);

}  // namespace pedilab

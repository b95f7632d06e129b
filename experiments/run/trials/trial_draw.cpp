#include "experiments/run/trials/trial_draw.hpp"

#include <cmath>
#include <numbers>
#include <random>

namespace pedilab {

Eigen::Vector2d TrialDraw::push_force() const {
  const double a = direction_deg * std::numbers::pi / 180.0;
  return impulse / push_duration * Eigen::Vector2d(std::cos(a), std::sin(a));
}

TrialDraw draw_trial(const TrialDistribution& spec, int trial, int links) {
  // One generator per trial, seeded by the pair: no trial's draws depend on another's.
  std::seed_seq seq{spec.seed, static_cast<unsigned>(trial), 0x7e57u};
  std::mt19937_64 rng(seq);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  const auto uniform = [&](const UniformRange& r) { return r.first + (r.second - r.first) * unit(rng); };
  // Always the same number of draws in the same order, whatever the section enables.
  TrialDraw d;
  d.trial = trial;
  d.impulse = uniform(spec.push.impulse);
  d.direction_deg = uniform(spec.push.direction_deg);
  d.push_time_share = uniform(spec.push.time_share);
  d.push_duration = spec.push.duration;
  const PerturbationDistribution& p = spec.perturb;
  d.mass_scales.resize(static_cast<std::size_t>(links));
  for (double& s : d.mass_scales) s = 1.0 + p.mass_scale * (2.0 * unit(rng) - 1.0);
  const double radius = p.trunk_com_offset * std::sqrt(unit(rng));  // uniform in the disc
  const double angle = 2.0 * std::numbers::pi * unit(rng);
  d.trunk_com_offset = radius * Eigen::Vector2d(std::cos(angle), std::sin(angle));
  const double friction = unit(rng);
  d.friction = p.friction ? p.friction->first + (p.friction->second - p.friction->first) * friction : 0.0;
  d.servo_gain_scale = 1.0 + p.servo_gain_scale * (2.0 * unit(rng) - 1.0);
  d.latency = uniform(p.latency);
  d.com_noise = p.com_noise;
  d.noise_seed = rng();
  // The sensor and floor keys, added later: drawn after all of the above, a fixed number of draws.
  d.sensor_latency = uniform(p.sensor_latency);
  for (int k = 0; k < 3; ++k) d.gyro_bias(k) = p.gyro_bias * (2.0 * unit(rng) - 1.0);
  for (int k = 0; k < 3; ++k) d.accelerometer_bias(k) = p.accelerometer_bias * (2.0 * unit(rng) - 1.0);
  d.sensor_noise_seed = rng();
  d.force_noise = p.force_noise;
  d.torque_noise = p.torque_noise;
  d.gyro_noise = p.gyro_noise;
  d.accelerometer_noise = p.accelerometer_noise;
  d.floor_tilt_deg = uniform(p.floor_tilt_deg);
  d.floor_tilt_axis_deg = 360.0 * unit(rng);
  d.floor_step = uniform(p.floor_step);
  d.floor_step_foot = unit(rng) < 0.5 ? StepFoot::Left : StepFoot::Right;
  return d;
}

}  // namespace pedilab

#include "experiments/run/trials/trial_distribution.hpp"

namespace pedilab {

namespace {

// A map {a: number, b: number} (either may be left out), each within [0, its most].
void read_pair(const YamlReader& r, const YAML::Node& node, const std::string& path, const char* a, double& va,
               double most_a, const char* b, double& vb, double most_b) {
  r.expect_map(node, path, {a, b});
  if (auto v = r.optional(node, path, a)) va = r.within(*v, path + "." + a, 0.0, most_a);
  if (auto v = r.optional(node, path, b)) vb = r.within(*v, path + "." + b, 0.0, most_b);
}

// The sensor keys (the ranges: far beyond any real sensor, short of nonsense).
void read_sensor_perturbations(const YamlReader& r, const YAML::Node& perturb, const std::string& pp,
                               PerturbationDistribution& d) {
  // The driver's reference history bounds a latency (MujocoRobotSettings::max_latency).
  if (auto v = r.optional(perturb, pp, "sensor_latency")) d.sensor_latency = r.range(*v, pp + ".sensor_latency", 0.0, 0.05);
  if (auto v = r.optional(perturb, pp, "ft_noise")) {
    read_pair(r, *v, pp + ".ft_noise", "force", d.force_noise, 100.0, "torque", d.torque_noise, 10.0);
  }
  if (auto v = r.optional(perturb, pp, "imu_noise")) {
    read_pair(r, *v, pp + ".imu_noise", "gyro", d.gyro_noise, 1.0, "accelerometer", d.accelerometer_noise, 10.0);
  }
  if (auto v = r.optional(perturb, pp, "imu_bias")) {
    read_pair(r, *v, pp + ".imu_bias", "gyro", d.gyro_bias, 0.5, "accelerometer", d.accelerometer_bias, 5.0);
  }
}

PushDistribution read_push(const YamlReader& r, const YAML::Node& push, const std::string& pp) {
  r.expect_map(push, pp, {"impulse", "duration", "direction_deg", "time"});
  PushDistribution d;
  d.impulse = r.range(r.required(push, pp, "impulse"), pp + ".impulse", 0.0, 1e3);
  if (auto v = r.optional(push, pp, "duration")) d.duration = r.positive(*v, pp + ".duration");
  if (auto v = r.optional(push, pp, "direction_deg")) d.direction_deg = r.range(*v, pp + ".direction_deg", -360.0, 720.0);
  if (auto v = r.optional(push, pp, "time")) d.time_share = r.range(*v, pp + ".time", 0.0, 1.0);
  return d;
}

PerturbationDistribution read_perturb(const YamlReader& r, const YAML::Node& perturb, const std::string& pp) {
  r.expect_map(perturb, pp, {"mass_scale", "trunk_com_offset", "friction", "servo_gain_scale", "latency", "com_noise",
                             "sensor_latency", "ft_noise", "imu_noise", "imu_bias", "floor_tilt_deg", "floor_step"});
  PerturbationDistribution d;
  if (auto v = r.optional(perturb, pp, "mass_scale")) d.mass_scale = r.within(*v, pp + ".mass_scale", 0.0, 0.9);
  if (auto v = r.optional(perturb, pp, "trunk_com_offset")) d.trunk_com_offset = r.within(*v, pp + ".trunk_com_offset", 0.0, 0.1);
  if (auto v = r.optional(perturb, pp, "friction")) {
    d.friction = r.range(*v, pp + ".friction", 0.0, 10.0);
    if (!(d.friction->first > 0.0)) r.fail(*v, pp + ".friction", "must be > 0");
  }
  if (auto v = r.optional(perturb, pp, "servo_gain_scale")) d.servo_gain_scale = r.within(*v, pp + ".servo_gain_scale", 0.0, 0.9);
  if (auto v = r.optional(perturb, pp, "latency")) d.latency = r.range(*v, pp + ".latency", 0.0, 0.1);
  if (auto v = r.optional(perturb, pp, "com_noise")) d.com_noise = r.within(*v, pp + ".com_noise", 0.0, 0.1);
  read_sensor_perturbations(r, perturb, pp, d);
  if (auto v = r.optional(perturb, pp, "floor_tilt_deg")) d.floor_tilt_deg = r.range(*v, pp + ".floor_tilt_deg", 0.0, 10.0);
  if (auto v = r.optional(perturb, pp, "floor_step")) d.floor_step = r.range(*v, pp + ".floor_step", 0.0, 0.05);
  return d;
}

}  // namespace

void read_trial_distribution(const YamlReader& r, const YAML::Node& node, const std::string& path,
                             TrialDistribution& d) {
  if (auto seed = r.optional(node, path, "seed")) {
    const int v = r.integer(*seed, path + ".seed");
    if (v < 0) r.fail(*seed, path + ".seed", "must be >= 0");
    d.seed = static_cast<unsigned>(v);
  }
  if (auto estimator = r.optional(node, path, "estimator")) {
    d.estimator = r.string(*estimator, path + ".estimator");
    if (d.estimator != "simulator" && d.estimator != "kinematic") {
      r.fail(*estimator, path + ".estimator", "must be simulator or kinematic");
    }
  }
  if (auto push = r.optional(node, path, "push")) d.push = read_push(r, *push, path + ".push");
  if (auto perturb = r.optional(node, path, "perturb")) d.perturb = read_perturb(r, *perturb, path + ".perturb");
}

}  // namespace pedilab

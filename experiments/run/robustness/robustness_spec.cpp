#include "experiments/run/robustness/robustness_spec.hpp"

#include <algorithm>

#include <fmt/format.h>

#include "core/driver/replan_blend.hpp"
#include "core/planning/registry.hpp"
#include "experiments/run/experiment_spec.hpp"
#include "experiments/run/replan_every.hpp"

namespace pedilab {

namespace {

// A [lower, upper] range, or a single number for a fixed value; within [least, most].
UniformRange read_range(const YamlReader& r, const YAML::Node& node, const std::string& path, double least,
                        double most) {
  UniformRange out;
  if (node.IsScalar()) {
    out.first = out.second = r.number(node, path);
  } else {
    const auto v = r.numbers(node, path, 2);
    out = {v[0], v[1]};
    if (!(out.first <= out.second)) r.fail(node, path, fmt::format("must be [lower, upper] with lower <= upper, got [{}, {}]", v[0], v[1]));
  }
  if (out.first < least || out.second > most) r.fail(node, path, fmt::format("must lie within [{}, {}]", least, most));
  return out;
}

double read_within(const YamlReader& r, const YAML::Node& node, const std::string& path, double least, double most) {
  const double v = r.number(node, path);
  if (v < least || v > most) r.fail(node, path, fmt::format("must lie within [{}, {}], got {}", least, most, v));
  return v;
}

// A map {a: number, b: number} (either may be left out), each within [0, its most].
void read_pair(const YamlReader& r, const YAML::Node& node, const std::string& path, const char* a, double& va,
               double most_a, const char* b, double& vb, double most_b) {
  r.expect_map(node, path, {a, b});
  if (auto v = r.optional(node, path, a)) va = read_within(r, *v, path + "." + a, 0.0, most_a);
  if (auto v = r.optional(node, path, b)) vb = read_within(r, *v, path + "." + b, 0.0, most_b);
}

// The sensor keys (the ranges: far beyond any real sensor, short of nonsense).
void read_sensor_perturbations(const YamlReader& r, const YAML::Node& perturb, const std::string& pp,
                               PerturbationDistribution& d) {
  // The driver's reference history bounds a latency (MujocoRobotSettings::max_latency).
  if (auto v = r.optional(perturb, pp, "sensor_latency")) d.sensor_latency = read_range(r, *v, pp + ".sensor_latency", 0.0, 0.05);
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

}  // namespace

RobustnessSpec read_robustness(const YamlReader& r, const YAML::Node& node, const ExperimentSpec& spec,
                               const Registries& registries) {
  const std::string p = "robustness";
  r.expect_map(node, p,
               {"trials", "seed", "modes", "planners", "stabilisers", "stepping", "scenarios", "estimator", "replan_every",
                "replan_blend", "push", "perturb", "capacity"});
  RobustnessSpec s;
  const YAML::Node trials = r.required(node, p, "trials");
  s.trials = r.integer(trials, "robustness.trials");
  if (s.trials < 1) r.fail(trials, "robustness.trials", "must be >= 1");
  if (auto seed = r.optional(node, p, "seed")) {
    const int v = r.integer(*seed, "robustness.seed");
    if (v < 0) r.fail(*seed, "robustness.seed", "must be >= 0");
    s.seed = static_cast<unsigned>(v);
  }
  const YAML::Node modes = r.required(node, p, "modes");
  s.modes = r.strings(modes, "robustness.modes");
  for (std::size_t i = 0; i < s.modes.size(); ++i) {
    if (s.modes[i] != "playback" && s.modes[i] != "online") {
      r.fail(modes[i], index_path("robustness.modes", i), "must be playback or online");
    }
    if (std::count(s.modes.begin(), s.modes.end(), s.modes[i]) > 1) r.fail(modes[i], index_path("robustness.modes", i), "given twice");
  }
  if (auto planners = r.optional(node, p, "planners")) {
    s.planners = r.strings(*planners, "robustness.planners");
    for (std::size_t i = 0; i < s.planners.size(); ++i) {
      if (!spec.variant_named(s.planners[i])) {
        r.fail((*planners)[i], index_path("robustness.planners", i),
               fmt::format("'{}' is not one of the experiment's planners", s.planners[i]));
      }
    }
  } else {
    for (const PlannerVariant& v : spec.planners) {
      if (registries.planners.at(v.planner).traits.family != PlannerFamily::CrossCheck) s.planners.push_back(v.name);
    }
  }
  if (auto stabilisers = r.optional(node, p, "stabilisers")) {
    s.stabilisers = r.strings(*stabilisers, "robustness.stabilisers");
    for (std::size_t i = 0; i < s.stabilisers.size(); ++i) {
      if (!spec.stabiliser_named(s.stabilisers[i])) {
        std::vector<std::string> names;
        for (const StabiliserVariant& v : spec.stabilisers) names.push_back(v.name);
        r.fail((*stabilisers)[i], index_path("robustness.stabilisers", i),
               fmt::format("'{}' is not one of the experiment's stabilisers ({})", s.stabilisers[i],
                           fmt::join(names, ", ")));
      }
      if (std::count(s.stabilisers.begin(), s.stabilisers.end(), s.stabilisers[i]) > 1) {
        r.fail((*stabilisers)[i], index_path("robustness.stabilisers", i), "given twice");
      }
    }
  } else {
    for (const StabiliserVariant& v : spec.stabilisers) s.stabilisers.push_back(v.name);
  }
  if (auto stepping = r.optional(node, p, "stepping")) {
    s.stepping = r.strings(*stepping, "robustness.stepping");
    for (std::size_t i = 0; i < s.stepping.size(); ++i) {
      if (!spec.stepping_named(s.stepping[i])) {
        std::vector<std::string> names;
        for (const SteppingVariant& v : spec.stepping) names.push_back(v.name);
        r.fail((*stepping)[i], index_path("robustness.stepping", i),
               fmt::format("'{}' is not one of the experiment's stepping layers ({})", s.stepping[i],
                           fmt::join(names, ", ")));
      }
      if (std::count(s.stepping.begin(), s.stepping.end(), s.stepping[i]) > 1) {
        r.fail((*stepping)[i], index_path("robustness.stepping", i), "given twice");
      }
    }
  } else {
    for (const SteppingVariant& v : spec.stepping) s.stepping.push_back(v.name);
  }
  if (auto scenarios = r.optional(node, p, "scenarios")) {
    s.scenarios = r.strings(*scenarios, "robustness.scenarios");
    for (std::size_t i = 0; i < s.scenarios.size(); ++i) {
      if (std::none_of(spec.scenarios.begin(), spec.scenarios.end(), [&](const Scenario& sc) { return sc.name == s.scenarios[i]; })) {
        r.fail((*scenarios)[i], index_path("robustness.scenarios", i),
               fmt::format("'{}' is not one of the experiment's scenarios", s.scenarios[i]));
      }
    }
  } else {
    for (const Scenario& sc : spec.scenarios) s.scenarios.push_back(sc.name);
  }
  if (auto blend = r.optional(node, p, "replan_blend")) {
    try {
      s.replan_blend = checked_replan_blend(r.number(*blend, "robustness.replan_blend"));
    } catch (const std::invalid_argument& e) {
      r.fail(*blend, "robustness.replan_blend", e.what());
    }
  }
  if (auto estimator = r.optional(node, p, "estimator")) {
    s.estimator = r.string(*estimator, "robustness.estimator");
    if (s.estimator != "simulator" && s.estimator != "kinematic") {
      r.fail(*estimator, "robustness.estimator", "must be simulator or kinematic");
    }
  }
  if (auto replan = r.optional(node, p, "replan_every")) {
    s.replan_every = read_replan_rates(r, *replan, "robustness.replan_every");
    const bool online = std::find(s.modes.begin(), s.modes.end(), "online") != s.modes.end();
    for (std::size_t i = 0; i < s.replan_every.size(); ++i) {
      if (s.replan_every[i] && !online) {
        r.fail((*replan)[i], index_path("robustness.replan_every", i), "only online trials replan: modes has no online");
      }
    }
  }
  if (auto push = r.optional(node, p, "push")) {
    const std::string pp = "robustness.push";
    r.expect_map(*push, pp, {"impulse", "duration", "direction_deg", "time"});
    s.push.impulse = read_range(r, r.required(*push, pp, "impulse"), pp + ".impulse", 0.0, 1e3);
    if (auto d = r.optional(*push, pp, "duration")) s.push.duration = r.positive(*d, pp + ".duration");
    if (auto d = r.optional(*push, pp, "direction_deg")) s.push.direction_deg = read_range(r, *d, pp + ".direction_deg", -360.0, 720.0);
    if (auto t = r.optional(*push, pp, "time")) s.push.time_share = read_range(r, *t, pp + ".time", 0.0, 1.0);
  }
  if (auto perturb = r.optional(node, p, "perturb")) {
    const std::string pp = "robustness.perturb";
    r.expect_map(*perturb, pp, {"mass_scale", "trunk_com_offset", "friction", "servo_gain_scale", "latency", "com_noise",
                                "sensor_latency", "ft_noise", "imu_noise", "imu_bias", "floor_tilt_deg", "floor_step"});
    PerturbationDistribution& d = s.perturb;
    if (auto v = r.optional(*perturb, pp, "mass_scale")) d.mass_scale = read_within(r, *v, pp + ".mass_scale", 0.0, 0.9);
    if (auto v = r.optional(*perturb, pp, "trunk_com_offset")) d.trunk_com_offset = read_within(r, *v, pp + ".trunk_com_offset", 0.0, 0.1);
    if (auto v = r.optional(*perturb, pp, "friction")) {
      d.friction = read_range(r, *v, pp + ".friction", 0.0, 10.0);
      if (!(d.friction->first > 0.0)) r.fail(*v, pp + ".friction", "must be > 0");
    }
    if (auto v = r.optional(*perturb, pp, "servo_gain_scale")) d.servo_gain_scale = read_within(r, *v, pp + ".servo_gain_scale", 0.0, 0.9);
    if (auto v = r.optional(*perturb, pp, "latency")) d.latency = read_range(r, *v, pp + ".latency", 0.0, 0.1);
    if (auto v = r.optional(*perturb, pp, "com_noise")) d.com_noise = read_within(r, *v, pp + ".com_noise", 0.0, 0.1);
    read_sensor_perturbations(r, *perturb, pp, d);
    if (auto v = r.optional(*perturb, pp, "floor_tilt_deg")) d.floor_tilt_deg = read_range(r, *v, pp + ".floor_tilt_deg", 0.0, 10.0);
    if (auto v = r.optional(*perturb, pp, "floor_step")) d.floor_step = read_range(r, *v, pp + ".floor_step", 0.0, 0.05);
  }
  if (auto capacity = r.optional(node, p, "capacity")) {
    const std::string cp = "robustness.capacity";
    r.expect_map(*capacity, cp, {"directions", "tolerance", "time", "max_impulse"});
    CapacitySpec c;
    if (auto v = r.optional(*capacity, cp, "directions")) {
      c.directions = r.integer(*v, cp + ".directions");
      if (c.directions < 1 || c.directions > 360) r.fail(*v, cp + ".directions", "must be within [1, 360]");
    }
    if (auto v = r.optional(*capacity, cp, "tolerance")) c.tolerance = r.positive(*v, cp + ".tolerance");
    if (auto v = r.optional(*capacity, cp, "time")) c.time_share = read_within(r, *v, cp + ".time", 0.0, 1.0);
    if (auto v = r.optional(*capacity, cp, "max_impulse")) c.max_impulse = r.positive(*v, cp + ".max_impulse");
    if (c.tolerance >= c.max_impulse) r.fail(*capacity, cp + ".tolerance", "must be smaller than max_impulse");
    s.capacity = c;
  }
  return s;
}

}  // namespace pedilab

#include "experiments/run/robustness/robustness_spec.hpp"

#include <algorithm>
#include <optional>

#include <fmt/format.h>
#include <fmt/ranges.h>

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

// Names out of the experiment's `known` ones (`what`: "planners", "stabilisers", ...), each once;
// nullopt when the key is absent (the caller's default then).
std::optional<std::vector<std::string>> read_subset(const YamlReader& r, const YAML::Node& node, const std::string& key,
                                                    const std::vector<std::string>& known, const std::string& what) {
  const std::string path = "robustness." + key;
  const auto list = r.optional(node, "robustness", key);
  if (!list) return std::nullopt;
  std::vector<std::string> names = r.strings(*list, path);
  for (std::size_t i = 0; i < names.size(); ++i) {
    if (std::find(known.begin(), known.end(), names[i]) == known.end()) {
      r.fail((*list)[i], index_path(path, i),
             fmt::format("'{}' is not one of the experiment's {} ({})", names[i], what, fmt::join(known, ", ")));
    }
    const auto earlier = names.begin() + static_cast<std::ptrdiff_t>(i);
    if (std::find(names.begin(), earlier, names[i]) != earlier) r.fail((*list)[i], index_path(path, i), "given twice");
  }
  return names;
}

template <class Items, class NameOf>
std::vector<std::string> names_of(const Items& items, NameOf name_of) {
  std::vector<std::string> names;
  for (const auto& item : items) names.push_back(name_of(item));
  return names;
}

void read_trials_and_modes(const YamlReader& r, const YAML::Node& node, RobustnessSpec& s) {
  const YAML::Node trials = r.required(node, "robustness", "trials");
  s.trials = r.integer(trials, "robustness.trials");
  if (s.trials < 1) r.fail(trials, "robustness.trials", "must be >= 1");
  if (auto seed = r.optional(node, "robustness", "seed")) {
    const int v = r.integer(*seed, "robustness.seed");
    if (v < 0) r.fail(*seed, "robustness.seed", "must be >= 0");
    s.seed = static_cast<unsigned>(v);
  }
  const YAML::Node modes = r.required(node, "robustness", "modes");
  s.modes = r.strings(modes, "robustness.modes");
  for (std::size_t i = 0; i < s.modes.size(); ++i) {
    if (s.modes[i] != "playback" && s.modes[i] != "online") {
      r.fail(modes[i], index_path("robustness.modes", i), "must be playback or online");
    }
    if (std::count(s.modes.begin(), s.modes.end(), s.modes[i]) > 1) r.fail(modes[i], index_path("robustness.modes", i), "given twice");
  }
}

// The planners, stabilisers, stepping layers and scenarios the trials compare: subsets of the
// experiment's (by default all of them; the planners but the cross-checks, which plan as bcr).
void read_factors(const YamlReader& r, const YAML::Node& node, const ExperimentSpec& spec, const Registries& registries,
                  RobustnessSpec& s) {
  const auto planners = names_of(spec.planners, [](const PlannerVariant& v) { return v.name; });
  if (auto named = read_subset(r, node, "planners", planners, "planners")) {
    s.planners = *named;
  } else {
    for (const PlannerVariant& v : spec.planners) {
      if (registries.planners.at(v.planner).traits.family != kCrossCheckFamily) s.planners.push_back(v.name);
    }
  }
  const auto stabilisers = names_of(spec.stabilisers, [](const StabiliserVariant& v) { return v.name; });
  s.stabilisers = read_subset(r, node, "stabilisers", stabilisers, "stabilisers").value_or(stabilisers);
  const auto stepping = names_of(spec.stepping, [](const SteppingVariant& v) { return v.name; });
  s.stepping = read_subset(r, node, "stepping", stepping, "stepping layers").value_or(stepping);
  const auto scenarios = names_of(spec.scenarios, [](const Scenario& sc) { return sc.name; });
  s.scenarios = read_subset(r, node, "scenarios", scenarios, "scenarios").value_or(scenarios);
}

// How the online trials run: replan_blend, estimator, replan_every (online only).
void read_online_settings(const YamlReader& r, const YAML::Node& node, RobustnessSpec& s) {
  const std::string p = "robustness";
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
}

PushDistribution read_push(const YamlReader& r, const YAML::Node& push) {
  const std::string pp = "robustness.push";
  r.expect_map(push, pp, {"impulse", "duration", "direction_deg", "time"});
  PushDistribution d;
  d.impulse = read_range(r, r.required(push, pp, "impulse"), pp + ".impulse", 0.0, 1e3);
  if (auto v = r.optional(push, pp, "duration")) d.duration = r.positive(*v, pp + ".duration");
  if (auto v = r.optional(push, pp, "direction_deg")) d.direction_deg = read_range(r, *v, pp + ".direction_deg", -360.0, 720.0);
  if (auto v = r.optional(push, pp, "time")) d.time_share = read_range(r, *v, pp + ".time", 0.0, 1.0);
  return d;
}

PerturbationDistribution read_perturb(const YamlReader& r, const YAML::Node& perturb) {
  const std::string pp = "robustness.perturb";
  r.expect_map(perturb, pp, {"mass_scale", "trunk_com_offset", "friction", "servo_gain_scale", "latency", "com_noise",
                             "sensor_latency", "ft_noise", "imu_noise", "imu_bias", "floor_tilt_deg", "floor_step"});
  PerturbationDistribution d;
  if (auto v = r.optional(perturb, pp, "mass_scale")) d.mass_scale = read_within(r, *v, pp + ".mass_scale", 0.0, 0.9);
  if (auto v = r.optional(perturb, pp, "trunk_com_offset")) d.trunk_com_offset = read_within(r, *v, pp + ".trunk_com_offset", 0.0, 0.1);
  if (auto v = r.optional(perturb, pp, "friction")) {
    d.friction = read_range(r, *v, pp + ".friction", 0.0, 10.0);
    if (!(d.friction->first > 0.0)) r.fail(*v, pp + ".friction", "must be > 0");
  }
  if (auto v = r.optional(perturb, pp, "servo_gain_scale")) d.servo_gain_scale = read_within(r, *v, pp + ".servo_gain_scale", 0.0, 0.9);
  if (auto v = r.optional(perturb, pp, "latency")) d.latency = read_range(r, *v, pp + ".latency", 0.0, 0.1);
  if (auto v = r.optional(perturb, pp, "com_noise")) d.com_noise = read_within(r, *v, pp + ".com_noise", 0.0, 0.1);
  read_sensor_perturbations(r, perturb, pp, d);
  if (auto v = r.optional(perturb, pp, "floor_tilt_deg")) d.floor_tilt_deg = read_range(r, *v, pp + ".floor_tilt_deg", 0.0, 10.0);
  if (auto v = r.optional(perturb, pp, "floor_step")) d.floor_step = read_range(r, *v, pp + ".floor_step", 0.0, 0.05);
  return d;
}

CapacitySpec read_capacity(const YamlReader& r, const YAML::Node& capacity) {
  const std::string cp = "robustness.capacity";
  r.expect_map(capacity, cp, {"directions", "tolerance", "time", "max_impulse"});
  CapacitySpec c;
  if (auto v = r.optional(capacity, cp, "directions")) {
    c.directions = r.integer(*v, cp + ".directions");
    if (c.directions < 1 || c.directions > 360) r.fail(*v, cp + ".directions", "must be within [1, 360]");
  }
  if (auto v = r.optional(capacity, cp, "tolerance")) c.tolerance = r.positive(*v, cp + ".tolerance");
  if (auto v = r.optional(capacity, cp, "time")) c.time_share = read_within(r, *v, cp + ".time", 0.0, 1.0);
  if (auto v = r.optional(capacity, cp, "max_impulse")) c.max_impulse = r.positive(*v, cp + ".max_impulse");
  if (c.tolerance >= c.max_impulse) r.fail(capacity, cp + ".tolerance", "must be smaller than max_impulse");
  return c;
}

}  // namespace

RobustnessSpec read_robustness(const YamlReader& r, const YAML::Node& node, const ExperimentSpec& spec,
                               const Registries& registries) {
  const std::string p = "robustness";
  r.expect_map(node, p,
               {"trials", "seed", "modes", "planners", "stabilisers", "stepping", "scenarios", "estimator", "replan_every",
                "replan_blend", "push", "perturb", "capacity"});
  RobustnessSpec s;
  read_trials_and_modes(r, node, s);
  read_factors(r, node, spec, registries, s);
  read_online_settings(r, node, s);
  if (auto push = r.optional(node, p, "push")) s.push = read_push(r, *push);
  if (auto perturb = r.optional(node, p, "perturb")) s.perturb = read_perturb(r, *perturb);
  if (auto capacity = r.optional(node, p, "capacity")) s.capacity = read_capacity(r, *capacity);
  return s;
}

}  // namespace pedilab

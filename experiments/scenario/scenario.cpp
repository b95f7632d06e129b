#include "experiments/scenario/scenario.hpp"

#include <cmath>

#include <fmt/format.h>

namespace pedilab {

IntervalSettings IntervalOverrides::applied_to(IntervalSettings s) const {
  if (T) s.T = *T;
  if (beta) s.beta = *beta;
  if (lift) s.lift = *lift;
  if (com_height) s.com_height = *com_height;
  if (alpha) s.alpha = *alpha;
  for (std::size_t a = 0; a < 2; ++a) {
    if (weights[a]) s.weights[a] = *weights[a];
  }
  return s;
}

namespace {

StepCommand resolve(const StepSpec& spec, const IntervalSettings& defaults) {
  const IntervalSettings s = spec.overrides.applied_to(defaults);
  StepCommand c;
  c.foot = spec.foot;
  c.target = spec.target;
  c.T = s.T;
  c.beta = s.beta;
  c.lift = s.lift;
  c.alpha = s.alpha;
  c.com_height = s.com_height;
  c.weights = s.weights;
  return c;
}

void resolve_steps(Scenario& s) {
  s.steps.clear();
  Feet feet = s.initial.feet;  // a step without a heading keeps its foot's
  for (const StepSpec& spec : s.specs) {
    StepCommand c = resolve(spec, s.defaults);
    if (c.foot != StepFoot::Stay) {
      c.yaw = spec.yaw.value_or(feet.yaw_of(c.foot));
      feet.yaw_of(c.foot) = c.yaw;
    }
    s.steps.push_back(c);
  }
}

constexpr double kDegree = 1.0 / kDegreesPerRadian;  // [rad]

// Each resolved step's heading at most kMaxStepYaw from its stance foot's.
void check_step_turns(const YamlReader& r, const YAML::Node& steps, const Scenario& s) {
  Feet feet = s.initial.feet;
  for (std::size_t i = 0; i < s.steps.size(); ++i) {
    const StepCommand& c = s.steps[i];
    if (c.foot == StepFoot::Stay) continue;
    const double turn = yaw_difference(c.yaw, feet.yaw_of(other_foot(c.foot)));
    if (std::abs(turn) > kMaxStepYaw + 1e-12) {
      r.fail(steps[i], child_path(index_path("steps", i), "yaw_deg"),
             fmt::format("{:.1f} deg from the stance foot's heading, beyond the {:.0f} deg a step may turn",
                         turn / kDegree, kMaxStepYaw / kDegree));
    }
    feet.yaw_of(c.foot) = c.yaw;
  }
}

Eigen::Vector3d vector3(const YamlReader& r, const YAML::Node& node, const std::string& path) {
  const auto v = r.numbers(node, path, 3);
  return {v[0], v[1], v[2]};
}

RelaxationWeights weights_of(const YamlReader& r, const YAML::Node& node, const std::string& path) {
  const auto q = r.numbers(node, path, 4);
  for (std::size_t i = 0; i < 4; ++i) {
    if (!(q[i] > 0.0)) {
      r.fail(node, path, fmt::format("must be four numbers > 0, got q{} = {}", i + 1, q[i]));
    }
  }
  return {q[0], q[1], q[2], q[3]};
}

// Reads `weights: {x: [...], y: [...]}`; axes that are absent stay unset.
std::array<std::optional<RelaxationWeights>, 2> read_weights(const YamlReader& r, const YAML::Node& node,
                                                             const std::string& path) {
  r.expect_map(node, path, {"x", "y"});
  std::array<std::optional<RelaxationWeights>, 2> out;
  const char* axes[2] = {"x", "y"};
  for (std::size_t a = 0; a < 2; ++a) {
    if (const auto axis = r.optional(node, path, axes[a])) {
      out[a] = weights_of(r, *axis, child_path(path, axes[a]));
    }
  }
  return out;
}

// The interval settings present in `map` (the keys of `defaults`, also allowed in a step).
IntervalOverrides read_overrides(const YamlReader& r, const YAML::Node& map, const std::string& path) {
  IntervalOverrides o;
  auto get = [&](const char* key) { return r.optional(map, path, key); };
  if (auto n = get("T")) o.T = r.positive(*n, child_path(path, "T"));
  if (auto n = get("beta")) o.beta = r.positive(*n, child_path(path, "beta"));
  if (auto n = get("lift")) o.lift = r.non_negative(*n, child_path(path, "lift"));
  if (auto n = get("com_height")) o.com_height = r.positive(*n, child_path(path, "com_height"));
  if (auto n = get("alpha")) {
    const std::string p = child_path(path, "alpha");
    const auto a = r.numbers(*n, p, 2);
    if (a[0] < 0.0 || a[1] < 0.0) {
      r.fail(*n, p, fmt::format("must be two numbers >= 0, got [{}, {}]", a[0], a[1]));
    }
    o.alpha = Eigen::Vector2d(a[0], a[1]);
  }
  return o;
}

StepFoot foot_of(const YamlReader& r, const YAML::Node& node, const std::string& path) {
  const std::string foot = r.string(node, path);
  if (foot == "L") return StepFoot::Left;
  if (foot == "R") return StepFoot::Right;
  if (foot == "S") return StepFoot::Stay;
  r.fail(node, path, fmt::format("must be L, R or S, got '{}'", foot));
}

StepSpec read_step(const YamlReader& r, const YAML::Node& node, const std::string& path) {
  r.expect_map(node, path, {"foot", "target", "yaw_deg", "T", "beta", "lift", "alpha", "com_height", "weights"});
  StepSpec spec;
  spec.foot = foot_of(r, r.required(node, path, "foot"), child_path(path, "foot"));
  const YAML::Node target = r.required(node, path, "target");
  const std::string target_path = child_path(path, "target");
  if (spec.foot == StepFoot::Stay) {
    if (!target.IsSequence() || (target.size() != 2 && target.size() != 3)) {
      r.fail(target, target_path, "must be the horizontal COM target [x, y] (or [x, y, z])");
    }
    const auto v = r.numbers(target, target_path, target.size());
    spec.target = {v[0], v[1], 0.0};
  } else {
    spec.target = vector3(r, target, target_path);
  }
  if (const auto yaw = r.optional(node, path, "yaw_deg")) {
    const std::string yaw_path = child_path(path, "yaw_deg");
    if (spec.foot == StepFoot::Stay) r.fail(*yaw, yaw_path, "a stay (S) does not turn a foot");
    spec.yaw = r.number(*yaw, yaw_path) * kDegree;
  }
  spec.overrides = read_overrides(r, node, path);
  if (auto w = r.optional(node, path, "weights")) {
    spec.overrides.weights = read_weights(r, *w, child_path(path, "weights"));
  }
  return spec;
}

IntervalSettings read_defaults(const YamlReader& r, const YAML::Node& root) {
  const YAML::Node d = r.required(root, "", "defaults");
  r.expect_map(d, "defaults", {"T", "beta", "lift", "alpha", "com_height"});
  for (const char* key : {"T", "beta", "lift", "alpha", "com_height"}) r.required(d, "defaults", key);
  const YAML::Node w = r.required(root, "", "weights");
  const auto weights = read_weights(r, w, "weights");
  for (const char* axis : {"x", "y"}) r.required(w, "weights", axis);
  IntervalOverrides all = read_overrides(r, d, "defaults");
  all.weights = weights;
  return all.applied_to({});
}

// The steps the velocity commands imply at the defaults' T (again after a variation of T).
void make_velocity_specs(Scenario& s) {
  s.specs.clear();
  for (const VelocityStep& v : velocity_steps(s.velocity_commands, s.initial.feet, s.defaults.T)) {
    StepSpec spec;
    spec.foot = v.foot;
    spec.target = v.target;
    if (v.foot != StepFoot::Stay) spec.yaw = v.yaw;
    if (v.foot == StepFoot::Stay) spec.overrides.alpha = Eigen::Vector2d::Zero();  // come to rest
    s.specs.push_back(spec);
  }
}

VelocityCommand read_velocity_command(const YamlReader& r, const YAML::Node& node, const std::string& path) {
  r.expect_map(node, path, {"t", "vx", "vy", "yaw_rate"});
  VelocityCommand c;
  c.t = r.non_negative(r.required(node, path, "t"), child_path(path, "t"));
  c.velocity.x() = r.number(r.required(node, path, "vx"), child_path(path, "vx"));
  c.velocity.y() = r.number(r.required(node, path, "vy"), child_path(path, "vy"));
  if (const auto yaw = r.optional(node, path, "yaw_rate")) c.yaw_rate = r.number(*yaw, child_path(path, "yaw_rate")) * kDegree;
  return c;
}

// `velocity_commands` -> the steps they imply (velocity_steps.hpp).
void read_velocity_commands(const YamlReader& r, const YAML::Node& list, Scenario& s) {
  if (!list.IsSequence() || list.size() == 0) r.fail(list, "velocity_commands", "must be a non-empty list of commands");
  for (std::size_t i = 0; i < list.size(); ++i) {
    const std::string path = index_path("velocity_commands", i);
    const VelocityCommand c = read_velocity_command(r, list[i], path);
    if (i == 0 && c.t != 0.0) r.fail(list[i], child_path(path, "t"), fmt::format("the first command is at t = 0, not {}", c.t));
    if (i > 0 && !(c.t > s.velocity_commands.back().t)) {
      r.fail(list[i], child_path(path, "t"), fmt::format("{} s is not after the command before ({} s)", c.t, s.velocity_commands.back().t));
    }
    if (std::abs(c.yaw_rate) * s.defaults.T > kMaxStepYaw + 1e-12) {
      r.fail(list[i]["yaw_rate"], child_path(path, "yaw_rate"),
             fmt::format("{} deg/s turns a foot {:.1f} deg per step at T = {} s, beyond the {:.0f} deg a step may turn",
                         c.yaw_rate / kDegree, std::abs(c.yaw_rate) * s.defaults.T / kDegree, s.defaults.T,
                         kMaxStepYaw / kDegree));
    }
    s.velocity_commands.push_back(c);
  }
  if (!s.velocity_commands.back().stops()) {
    r.fail(list[list.size() - 1], index_path("velocity_commands", list.size() - 1),
           "the last command must be a stop (vx = vy = yaw_rate = 0): the walk has to end");
  }
  // A bound on the queue (a typo's hour-long walk at T = 1 ms would be millions of intervals).
  constexpr double kMaxIntervals = 1e4;
  const double intervals = s.velocity_commands.back().t / s.defaults.T;
  if (intervals > kMaxIntervals) {
    r.fail(list[list.size() - 1], child_path(index_path("velocity_commands", list.size() - 1), "t"),
           fmt::format("{} s at T = {} s is {:.0f} intervals, more than {:.0f}", s.velocity_commands.back().t,
                       s.defaults.T, intervals, kMaxIntervals));
  }
  if (!(s.initial.feet.left.y() > s.initial.feet.right.y())) {
    r.fail(list, "velocity_commands", "the initial left foot must stand left (+y) of the right one");
  }
  make_velocity_specs(s);
}

Scenario read_scenario(const YamlReader& r) {
  const YAML::Node& root = r.root();
  r.expect_map(root, "", {"name", "description", "initial", "weights", "defaults", "steps", "velocity_commands"});
  Scenario s;
  s.name = r.string(r.required(root, "", "name"), "name");
  if (auto d = r.optional(root, "", "description")) s.description = r.string(*d, "description");

  const YAML::Node initial = r.required(root, "", "initial");
  r.expect_map(initial, "initial", {"right_foot", "left_foot", "com"});
  s.initial.feet.right = vector3(r, r.required(initial, "initial", "right_foot"), "initial.right_foot");
  s.initial.feet.left = vector3(r, r.required(initial, "initial", "left_foot"), "initial.left_foot");
  const YAML::Node com = r.required(initial, "initial", "com");
  s.initial.com.position = vector3(r, com, "initial.com");
  if (!(s.initial.com.position.z() > 0.0)) {
    r.fail(com, "initial.com", "the COM must be above the ground (z > 0)");
  }

  s.defaults = read_defaults(r, root);
  const auto velocity = r.optional(root, "", "velocity_commands");
  if (velocity && root["steps"]) r.fail(*velocity, "velocity_commands", "give steps or velocity_commands, not both");
  if (velocity) {
    read_velocity_commands(r, *velocity, s);  // its rule bounds the turns (yaw_rate)
    resolve_steps(s);
    return s;
  }
  const YAML::Node steps = r.required(root, "", "steps");
  if (!steps.IsSequence() || steps.size() == 0) r.fail(steps, "steps", "must be a non-empty list of steps");
  for (std::size_t i = 0; i < steps.size(); ++i) s.specs.push_back(read_step(r, steps[i], index_path("steps", i)));
  resolve_steps(s);
  check_step_turns(r, steps, s);
  return s;
}

}  // namespace

Scenario Scenario::with_defaults(const IntervalOverrides& variation) const {
  Scenario out = *this;
  out.defaults = variation.applied_to(defaults);
  if (!out.velocity_commands.empty()) make_velocity_specs(out);
  resolve_steps(out);
  return out;
}

Scenario parse_scenario(const std::string& text, const std::string& file) {
  return read_scenario(YamlReader(file, text));
}

Scenario load_scenario(const std::filesystem::path& path) {
  return read_scenario(YamlReader::from_file(path));
}

}  // namespace pedilab

#include "experiments/scenario/scenario.hpp"

#include <fmt/format.h>

namespace pedilab {

namespace {

Eigen::Vector3d vector3(const YamlReader& r, const YAML::Node& node, const std::string& path) {
  const auto v = r.numbers(node, path, 3);
  return {v[0], v[1], v[2]};
}

RelaxationWeights weights_of(const YamlReader& r, const YAML::Node& node, const std::string& path) {
  const auto q = r.numbers(node, path, 4);
  for (std::size_t i = 0; i < 4; ++i) {
    if (!(q[i] > 0.0)) r.fail(node, path, fmt::format("must be four numbers > 0, got q{} = {}", i + 1, q[i]));
  }
  return {q[0], q[1], q[2], q[3]};
}

// Reads `weights: {x: [...], y: [...]}` into `out`; with `partial`, either axis may be absent.
void read_weights(const YamlReader& r, const YAML::Node& node, const std::string& path, bool partial,
                  std::array<RelaxationWeights, 2>& out) {
  r.expect_map(node, path, {"x", "y"});
  const char* axes[2] = {"x", "y"};
  for (std::size_t a = 0; a < 2; ++a) {
    const auto axis = r.optional(node, path, axes[a]);
    if (axis) {
      out[a] = weights_of(r, *axis, child_path(path, axes[a]));
    } else if (!partial) {
      r.fail(node, child_path(path, axes[a]), "missing");
    }
  }
}

// The interval settings shared by `defaults` and each step; with `partial` (a step) every key
// is optional and overrides what `into` holds.
void read_interval_settings(const YamlReader& r, const YAML::Node& map, const std::string& path,
                            bool partial, StepCommand& into) {
  auto get = [&](const char* key) -> std::optional<YAML::Node> {
    auto node = r.optional(map, path, key);
    if (!node && !partial) r.fail(map, child_path(path, key), "missing");
    return node;
  };
  if (auto n = get("T")) into.T = r.positive(*n, child_path(path, "T"));
  if (auto n = get("beta")) into.beta = r.positive(*n, child_path(path, "beta"));
  if (auto n = get("lift")) into.lift = r.non_negative(*n, child_path(path, "lift"));
  if (auto n = get("com_height")) into.com_height = r.positive(*n, child_path(path, "com_height"));
  if (auto n = get("alpha")) {
    const std::string p = child_path(path, "alpha");
    const auto a = r.numbers(*n, p, 2);
    if (a[0] < 0.0 || a[1] < 0.0) r.fail(*n, p, fmt::format("must be two numbers >= 0, got [{}, {}]", a[0], a[1]));
    into.alpha = {a[0], a[1]};
  }
}

StepFoot foot_of(const YamlReader& r, const YAML::Node& node, const std::string& path) {
  const std::string foot = r.string(node, path);
  if (foot == "L") return StepFoot::Left;
  if (foot == "R") return StepFoot::Right;
  if (foot == "S") return StepFoot::Stay;
  r.fail(node, path, fmt::format("must be L, R or S, got '{}'", foot));
}

StepCommand read_step(const YamlReader& r, const YAML::Node& node, const std::string& path,
                      const StepCommand& defaults) {
  r.expect_map(node, path, {"foot", "target", "T", "beta", "lift", "alpha", "com_height", "weights"});
  StepCommand c = defaults;
  c.foot = foot_of(r, r.required(node, path, "foot"), child_path(path, "foot"));
  const YAML::Node target = r.required(node, path, "target");
  const std::string target_path = child_path(path, "target");
  if (c.foot == StepFoot::Stay) {
    if (!target.IsSequence() || (target.size() != 2 && target.size() != 3)) {
      r.fail(target, target_path, "must be the horizontal COM target [x, y] (or [x, y, z])");
    }
    const auto v = r.numbers(target, target_path, target.size());
    c.target = {v[0], v[1], 0.0};
  } else {
    c.target = vector3(r, target, target_path);
  }
  read_interval_settings(r, node, path, true, c);
  if (auto w = r.optional(node, path, "weights")) read_weights(r, *w, child_path(path, "weights"), true, c.weights);
  return c;
}

Scenario read_scenario(const YamlReader& r) {
  const YAML::Node& root = r.root();
  r.expect_map(root, "", {"name", "description", "initial", "weights", "defaults", "steps"});
  Scenario s;
  s.name = r.string(r.required(root, "", "name"), "name");
  if (auto d = r.optional(root, "", "description")) s.description = r.string(*d, "description");

  const YAML::Node initial = r.required(root, "", "initial");
  r.expect_map(initial, "initial", {"right_foot", "left_foot", "com"});
  s.initial.feet.right = vector3(r, r.required(initial, "initial", "right_foot"), "initial.right_foot");
  s.initial.feet.left = vector3(r, r.required(initial, "initial", "left_foot"), "initial.left_foot");
  const YAML::Node com = r.required(initial, "initial", "com");
  s.initial.com.position = vector3(r, com, "initial.com");
  if (!(s.initial.com.position.z() > 0.0)) r.fail(com, "initial.com", "the COM must be above the ground (z > 0)");

  StepCommand defaults;
  read_weights(r, r.required(root, "", "weights"), "weights", false, defaults.weights);
  const YAML::Node d = r.required(root, "", "defaults");
  r.expect_map(d, "defaults", {"T", "beta", "lift", "alpha", "com_height"});
  read_interval_settings(r, d, "defaults", false, defaults);

  const YAML::Node steps = r.required(root, "", "steps");
  if (!steps.IsSequence() || steps.size() == 0) r.fail(steps, "steps", "must be a non-empty list of steps");
  for (std::size_t i = 0; i < steps.size(); ++i) {
    s.steps.push_back(read_step(r, steps[i], index_path("steps", i), defaults));
  }
  return s;
}

}  // namespace

Scenario parse_scenario(const std::string& text, const std::string& file) {
  return read_scenario(YamlReader(file, text));
}

Scenario load_scenario(const std::filesystem::path& path) {
  return read_scenario(YamlReader::from_file(path));
}

}  // namespace pedilab

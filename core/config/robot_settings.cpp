// robot.yaml -> RobotSettings through the project's YamlReader (refusals: file:line: key: reason).
#include "core/config/robot_settings.hpp"

#include <algorithm>
#include <numbers>
#include <optional>
#include <set>

#include <fmt/format.h>

namespace pedilab {

namespace {

int line_of(const YAML::Node& node) { return node.Mark().line + 1; }

class SettingsParser {
 public:
  explicit SettingsParser(const std::filesystem::path& file) : yaml_(YamlReader::from_file(file)) {
    settings_.file = file;
  }

  RobotSettings parse() {
    const YAML::Node& root = yaml_.root();
    if (root.IsMap() && root["extends"]) return extended(root);
    yaml_.expect_map(root, "",
                     {"model", "trunk", "feet", "rated_torque", "nominal_posture_deg", "held_joints", "trunk_yield_deg",
                      "narrowest_stance", "driver", "stabiliser"});

    settings_.model = existing_file(yaml_.required(root, "", "model"), "model");
    settings_.trunk = name(root, "", "trunk");

    const YAML::Node feet = yaml_.required(root, "", "feet");
    yaml_.expect_map(feet, "feet", {"left", "right"});
    settings_.left = foot(feet, "left");
    settings_.right = foot(feet, "right");
    if (settings_.left.body == settings_.right.body) {
      yaml_.fail(feet, "feet", fmt::format("both feet are body '{}'", settings_.left.body));
    }

    if (const auto rated = yaml_.optional(root, "", "rated_torque")) {
      settings_.rated_torque = yaml_.positive(*rated, "rated_torque");
      note("rated_torque", *rated);
    }

    if (const auto posture = yaml_.optional(root, "", "nominal_posture_deg")) {
      if (!posture->IsMap()) yaml_.fail(*posture, "nominal_posture_deg", "must be a map of joint: angle");
      std::set<std::string> seen;
      for (const auto& entry : *posture) {
        const std::string joint = yaml_.string(entry.first, "nominal_posture_deg");
        const std::string key = child_path("nominal_posture_deg", joint);
        if (!seen.insert(joint).second) yaml_.fail(entry.first, key, "given twice");
        settings_.nominal_posture.emplace_back(joint, yaml_.number(entry.second, key) * std::numbers::pi / 180.0);
        note(key, entry.first);
      }
    }
    if (const auto held = yaml_.optional(root, "", "held_joints")) {
      settings_.held_joints = yaml_.strings(*held, "held_joints");
      std::set<std::string> seen;
      for (std::size_t i = 0; i < settings_.held_joints.size(); ++i) {
        const std::string& joint = settings_.held_joints[i];
        const std::string key = child_path("held_joints", joint);
        if (!seen.insert(joint).second) yaml_.fail((*held)[i], index_path("held_joints", i), fmt::format("'{}' listed twice", joint));
        note(key, (*held)[i]);
      }
    }
    if (const auto yield = yaml_.optional(root, "", "trunk_yield_deg")) {
      constexpr double kYieldLimitDeg = 30.0;  // beyond, the trunk target would mean nothing
      const double deg = yaml_.non_negative(*yield, "trunk_yield_deg");
      if (deg > kYieldLimitDeg) yaml_.fail(*yield, "trunk_yield_deg", fmt::format("{} is above {} deg", deg, kYieldLimitDeg));
      settings_.trunk_yield = deg * std::numbers::pi / 180.0;
      note("trunk_yield_deg", *yield);
    }
    if (const auto stance = yaml_.optional(root, "", "narrowest_stance")) {
      const double width = yaml_.positive(*stance, "narrowest_stance");
      const double soles = settings_.sole_geometry().width;
      if (width < soles) {
        yaml_.fail(*stance, "narrowest_stance",
                   fmt::format("{} m is narrower than the soles' width ({} m): they would overlap", width, soles));
      }
      settings_.narrowest_stance = width;
      note("narrowest_stance", *stance);
    }
    if (const auto section = yaml_.optional(root, "", "driver")) settings_.driver = driver(*section);
    if (const auto stabiliser = yaml_.optional(root, "", "stabiliser")) {
      settings_.stabiliser = stabiliser_settings(*stabiliser);
    }
    return std::move(settings_);
  }

 private:
  void note(const std::string& key, const YAML::Node& node) { settings_.locations[key] = {settings_.file, line_of(node)}; }

  // A path relative to this file's folder, which must name a file.
  std::filesystem::path existing_file(const YAML::Node& node, const std::string& key) {
    const std::filesystem::path path = yaml_.string(node, key);
    const std::filesystem::path resolved = path.is_absolute() ? path : settings_.file.parent_path() / path;
    if (!std::filesystem::is_regular_file(resolved)) {
      yaml_.fail(node, key, fmt::format("no such file '{}'", resolved.string()));
    }
    note(key, node);
    return resolved;
  }

  // `extends: base.yaml` and optionally `model:`: the base's settings, with this file's model.
  RobotSettings extended(const YAML::Node& root) {
    yaml_.expect_map(root, "", {"extends", "model"});
    const YAML::Node extends = root["extends"];
    const std::filesystem::path base = existing_file(extends, "extends");
    RobotSettings settings = SettingsParser(base).parse();
    if (!settings.base.empty()) yaml_.fail(extends, "extends", fmt::format("'{}' extends another file: one level only", base.string()));
    settings.file = settings_.file;
    settings.base = base;
    settings.locations["extends"] = settings_.locations.at("extends");
    if (const auto model = yaml_.optional(root, "", "model")) {
      settings.model = existing_file(*model, "model");
      settings.locations["model"] = settings_.locations.at("model");
    }
    return settings;
  }

  std::string name(const YAML::Node& map, const std::string& path, const std::string& key) {
    const YAML::Node node = yaml_.required(map, path, key);
    const std::string value = yaml_.string(node, child_path(path, key));
    if (value.empty()) yaml_.fail(node, child_path(path, key), "must not be empty");
    note(child_path(path, key), node);
    return value;
  }

  Range range(const YAML::Node& map, const std::string& path, const std::string& key) const {
    const std::string where = child_path(path, key);
    const YAML::Node node = yaml_.required(map, path, key);
    const std::vector<double> v = yaml_.numbers(node, where, 2);
    if (!(v[0] < v[1])) yaml_.fail(node, where, fmt::format("lower {} is not below upper {}", v[0], v[1]));
    return {v[0], v[1]};
  }

  FootSettings foot(const YAML::Node& feet, const std::string& side) {
    const std::string path = child_path("feet", side);
    const YAML::Node node = yaml_.required(feet, "feet", side);
    yaml_.expect_map(node, path, {"body", "sole"});
    FootSettings f;
    f.body = name(node, path, "body");
    const std::string sole_path = child_path(path, "sole");
    const YAML::Node sole = yaml_.required(node, path, "sole");
    yaml_.expect_map(sole, sole_path, {"x", "y", "z"});
    f.sole.x = range(sole, sole_path, "x");
    f.sole.y = range(sole, sole_path, "y");
    f.sole.z = yaml_.number(yaml_.required(sole, sole_path, "z"), child_path(sole_path, "z"));
    return f;
  }

  // `path: {kp, kd}`. With `inherited` (a joint's override of the default servo) a key left out
  // keeps the default's value; without it both are required.
  ServoGains servo_gains(const YAML::Node& node, const std::string& path, const std::optional<ServoGains>& inherited,
                         bool kp_positive) {
    yaml_.expect_map(node, path, {"kp", "kd"});
    note(path, node);
    ServoGains gains = inherited.value_or(ServoGains{});
    const auto read = [&](const char* key, double& value, bool positive) {
      const std::string where = child_path(path, key);
      const auto v = inherited ? yaml_.optional(node, path, key) : std::optional(yaml_.required(node, path, key));
      if (!v) return;
      value = positive ? yaml_.positive(*v, where) : yaml_.non_negative(*v, where);
      note(where, *v);
    };
    read("kp", gains.kp, kp_positive);  // the default servo must be stiff; one joint may be limp
    read("kd", gains.kd, false);
    return gains;
  }

  RobotDriverSettings driver(const YAML::Node& node) {
    const std::string path = "driver";
    yaml_.expect_map(node, path,
                     {"servo", "joint_servos", "friction", "torsional_friction", "contact_time_constant", "timestep",
                      "substeps"});
    note(path, node);
    RobotDriverSettings d;
    // A key left out is the model's value or pedilab's default (core/driver/driver_defaults.hpp).
    const auto value = [&](const char* key, auto read) {
      using Value = decltype(read(YAML::Node(), std::string()));
      const std::string where = child_path(path, key);
      const auto v = yaml_.optional(node, path, key);
      if (!v) return std::optional<Value>();
      note(where, *v);
      return std::optional<Value>(read(*v, where));
    };
    const auto positive = [&](const YAML::Node& v, const std::string& where) { return yaml_.positive(v, where); };
    const auto non_negative = [&](const YAML::Node& v, const std::string& where) { return yaml_.non_negative(v, where); };
    if (const auto servo = yaml_.optional(node, path, "servo")) {
      d.servo = servo_gains(*servo, child_path(path, "servo"), std::nullopt, true);
    }
    if (const auto joints = yaml_.optional(node, path, "joint_servos")) {
      const std::string joints_path = child_path(path, "joint_servos");
      if (!joints->IsMap()) yaml_.fail(*joints, joints_path, "must be a map of joint: {kp, kd}");
      std::set<std::string> seen;
      for (const auto& entry : *joints) {
        const std::string joint = yaml_.string(entry.first, joints_path);
        const std::string key = child_path(joints_path, joint);
        if (!seen.insert(joint).second) yaml_.fail(entry.first, key, "given twice");
        d.joint_servos.emplace_back(joint, servo_gains(entry.second, key, d.servo, false));
        note(key, entry.first);
      }
    }
    d.friction = value("friction", positive);
    d.torsional_friction = value("torsional_friction", non_negative);
    d.timestep = value("timestep", positive);
    d.substeps = value("substeps", [&](const YAML::Node& v, const std::string& where) {
      const int n = yaml_.integer(v, where);
      if (n < 1) yaml_.fail(v, where, fmt::format("must be >= 1, got {}", n));
      return n;
    });
    // Softer than two physics steps, MuJoCo's contact would be an unresolved stiff spring. Checked
    // here against robot.yaml's timestep; against one from the model or pedilab by the driver.
    d.contact_time_constant = value("contact_time_constant", positive);
    if (d.contact_time_constant && d.timestep && *d.contact_time_constant < 2.0 * *d.timestep) {
      const std::string where = child_path(path, "contact_time_constant");
      yaml_.fail(node["contact_time_constant"], where,
                 fmt::format("must be at least two timesteps ({} s), got {}", 2.0 * *d.timestep, *d.contact_time_constant));
    }
    return d;
  }

  RobotStabiliserSettings stabiliser_settings(const YAML::Node& node) {
    yaml_.expect_map(node, "stabiliser", {"kind", "options"});
    RobotStabiliserSettings s;
    s.kind = name(node, "stabiliser", "kind");
    if (const auto options = yaml_.optional(node, "stabiliser", "options")) {
      stabiliser_options(*options, "stabiliser.options", "", s);
    }
    return s;
  }

  // The options map, nested maps flattened (`foot_damping: {gain: 1}` is `foot_damping.gain`).
  void stabiliser_options(const YAML::Node& map, const std::string& path, const std::string& prefix,
                          RobotStabiliserSettings& s) {
    if (!map.IsMap()) yaml_.fail(map, path, "must be a map of option: value");
    for (const auto& item : map) {
      const std::string key = (prefix.empty() ? "" : prefix + ".") + yaml_.string(item.first, path);
      const std::string where = child_path("stabiliser.options", key);
      if (item.second.IsMap()) {
        stabiliser_options(item.second, where, key, s);
        continue;
      }
      if (!item.second.IsScalar()) yaml_.fail(item.second, where, "must be a single value");
      for (const auto& [earlier, value] : s.options) {
        if (earlier == key) yaml_.fail(item.first, where, "given twice");
      }
      s.options.emplace_back(key, item.second.Scalar());
      note(where, item.second);
    }
  }

  YamlReader yaml_;
  RobotSettings settings_;
};

}  // namespace

const ServoGains* RobotDriverSettings::gains_of(std::string_view joint) const {
  for (const auto& [name, gains] : joint_servos) {
    if (name == joint) return &gains;
  }
  return servo ? &*servo : nullptr;
}

bool RobotDriverSettings::overrides(std::string_view joint) const {
  return std::any_of(joint_servos.begin(), joint_servos.end(), [&](const auto& entry) { return entry.first == joint; });
}

std::string RobotSettings::where(const std::string& key) const {
  const auto it = locations.find(key);
  if (it == locations.end()) return fmt::format("{}:0: {}", (base.empty() ? file : base).string(), key);
  return fmt::format("{}:{}: {}", it->second.file.string(), it->second.line, key);
}

RobotSettings load_robot_settings(const std::filesystem::path& file) { return SettingsParser(file).parse(); }

}  // namespace pedilab

// robot.yaml -> RobotSettings through the project's YamlReader (refusals: file:line: key: reason).
#include "core/robot/robot_settings.hpp"

#include <numbers>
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
    yaml_.expect_map(root, "", {"model", "trunk", "feet", "rated_torque", "nominal_posture_deg", "held_joints"});

    const YAML::Node model = yaml_.required(root, "", "model");
    const std::filesystem::path path = yaml_.string(model, "model");
    settings_.model = path.is_absolute() ? path : settings_.file.parent_path() / path;
    if (!std::filesystem::is_regular_file(settings_.model)) {
      yaml_.fail(model, "model", fmt::format("no such file '{}'", settings_.model.string()));
    }
    note("model", model);
    settings_.trunk = name(root, "", "trunk");

    const YAML::Node feet = yaml_.required(root, "", "feet");
    yaml_.expect_map(feet, "feet", {"left", "right"});
    settings_.left = foot(feet, "left");
    settings_.right = foot(feet, "right");
    if (settings_.left.body == settings_.right.body) {
      yaml_.fail(feet, "feet", fmt::format("both feet are body '{}'", settings_.left.body));
    }

    const YAML::Node rated = yaml_.required(root, "", "rated_torque");
    settings_.rated_torque = yaml_.positive(rated, "rated_torque");
    note("rated_torque", rated);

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
    return std::move(settings_);
  }

 private:
  void note(const std::string& key, const YAML::Node& node) { settings_.lines[key] = line_of(node); }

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

  YamlReader yaml_;
  RobotSettings settings_;
};

}  // namespace

std::string RobotSettings::where(const std::string& key) const {
  const auto it = lines.find(key);
  return fmt::format("{}:{}: {}", file.string(), it == lines.end() ? 0 : it->second, key);
}

RobotSettings load_robot_settings(const std::filesystem::path& file) { return SettingsParser(file).parse(); }

}  // namespace pedilab

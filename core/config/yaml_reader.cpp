#include "core/config/yaml_reader.hpp"

#include <cmath>
#include <fstream>
#include <set>
#include <sstream>

#include <fmt/format.h>

namespace pedilab {

namespace {

int line_of(const YAML::Node& node) {
  const YAML::Mark mark = node.Mark();
  return mark.line >= 0 ? mark.line + 1 : 0;
}

std::string shown(const YAML::Node& node) {
  if (!node.IsDefined() || node.IsNull()) return "nothing";
  if (node.IsScalar()) return fmt::format("'{}'", node.Scalar());
  if (node.IsSequence()) return fmt::format("a list of {}", node.size());
  return "a map";
}

}  // namespace

std::string child_path(const std::string& parent, const std::string& key) {
  return parent.empty() ? key : parent + "." + key;
}

std::string index_path(const std::string& parent, std::size_t index) {
  return fmt::format("{}[{}]", parent, index);
}

YamlReader::YamlReader(std::string file, const std::string& text) : file_(std::move(file)) {
  try {
    root_ = YAML::Load(text);
  } catch (const YAML::Exception& e) {
    throw ConfigError(fmt::format("{}:{}: (file): not valid YAML: {}", file_, e.mark.line + 1, e.msg));
  }
  if (!root_.IsMap()) throw ConfigError(fmt::format("{}:1: (file): must be a YAML map", file_));
}

YamlReader YamlReader::from_file(const std::filesystem::path& path) {
  std::ifstream in(path);
  if (!in) throw ConfigError(fmt::format("{}:0: (file): cannot be read", path.string()));
  std::stringstream text;
  text << in.rdbuf();
  return YamlReader(path.string(), text.str());
}

void YamlReader::fail(const YAML::Node& at, const std::string& key, const std::string& reason) const {
  throw ConfigError(fmt::format("{}:{}: {}: {}", file_, line_of(at), key.empty() ? "(file)" : key, reason));
}

void YamlReader::expect_map(const YAML::Node& node, const std::string& path,
                            std::span<const std::string_view> allowed) const {
  if (!node.IsMap()) fail(node, path, fmt::format("must be a map, got {}", shown(node)));
  std::set<std::string> seen;
  for (const auto& item : node) {
    if (!item.first.IsScalar()) fail(item.first, path, "keys must be plain names");
    const std::string& key = item.first.Scalar();
    bool known = false;
    for (auto a : allowed) known = known || a == key;
    if (!known) {
      fail(item.first, child_path(path, key),
           fmt::format("unknown key (allowed: {})", fmt::join(allowed, ", ")));
    }
    if (!seen.insert(key).second) fail(item.first, child_path(path, key), "given twice");
  }
}

std::optional<YAML::Node> YamlReader::optional(const YAML::Node& map, const std::string&,
                                               const std::string& key) const {
  for (const auto& item : map) {
    if (item.first.IsScalar() && item.first.Scalar() == key) return item.second;
  }
  return std::nullopt;
}

YAML::Node YamlReader::required(const YAML::Node& map, const std::string& path,
                                const std::string& key) const {
  if (auto node = optional(map, path, key)) return *node;
  fail(map, child_path(path, key), "missing");
}

double YamlReader::number(const YAML::Node& node, const std::string& path) const {
  if (!node.IsScalar()) fail(node, path, fmt::format("must be a number, got {}", shown(node)));
  double value = 0.0;
  try {
    value = node.as<double>();
  } catch (const YAML::Exception&) {
    fail(node, path, fmt::format("must be a number, got {}", shown(node)));
  }
  if (!std::isfinite(value)) fail(node, path, fmt::format("must be finite, got {}", shown(node)));
  return value;
}

double YamlReader::positive(const YAML::Node& node, const std::string& path) const {
  const double value = number(node, path);
  if (!(value > 0.0)) fail(node, path, fmt::format("must be > 0, got {}", shown(node)));
  return value;
}

double YamlReader::non_negative(const YAML::Node& node, const std::string& path) const {
  const double value = number(node, path);
  if (value < 0.0) fail(node, path, fmt::format("must be >= 0, got {}", shown(node)));
  return value;
}

double YamlReader::within(const YAML::Node& node, const std::string& path, double least, double most) const {
  const double value = number(node, path);
  if (value < least || value > most) fail(node, path, fmt::format("must lie within [{}, {}], got {}", least, most, value));
  return value;
}

std::pair<double, double> YamlReader::range(const YAML::Node& node, const std::string& path, double least,
                                            double most) const {
  std::pair<double, double> out;
  if (node.IsScalar()) {
    out.first = out.second = number(node, path);
  } else {
    const auto v = numbers(node, path, 2);
    out = {v[0], v[1]};
    if (!(out.first <= out.second)) fail(node, path, fmt::format("must be [lower, upper] with lower <= upper, got [{}, {}]", v[0], v[1]));
  }
  if (out.first < least || out.second > most) fail(node, path, fmt::format("must lie within [{}, {}]", least, most));
  return out;
}

int YamlReader::integer(const YAML::Node& node, const std::string& path) const {
  const double value = number(node, path);
  if (value != std::floor(value) || std::abs(value) > 1e9) {
    fail(node, path, fmt::format("must be an integer, got {}", shown(node)));
  }
  return static_cast<int>(value);
}

std::string YamlReader::string(const YAML::Node& node, const std::string& path) const {
  if (!node.IsScalar()) fail(node, path, fmt::format("must be a string, got {}", shown(node)));
  return node.Scalar();
}

bool YamlReader::boolean(const YAML::Node& node, const std::string& path) const {
  if (node.IsScalar()) {
    const std::string& s = node.Scalar();
    if (s == "true") return true;
    if (s == "false") return false;
  }
  fail(node, path, fmt::format("must be true or false, got {}", shown(node)));
}

std::vector<double> YamlReader::numbers(const YAML::Node& node, const std::string& path,
                                        std::size_t size) const {
  if (!node.IsSequence() || (size > 0 && node.size() != size) || node.size() == 0) {
    fail(node, path,
         size > 0 ? fmt::format("must be a list of {} numbers, got {}", size, shown(node))
                  : fmt::format("must be a non-empty list of numbers, got {}", shown(node)));
  }
  std::vector<double> out;
  for (std::size_t i = 0; i < node.size(); ++i) out.push_back(number(node[i], index_path(path, i)));
  return out;
}

std::vector<std::string> YamlReader::strings(const YAML::Node& node, const std::string& path) const {
  if (!node.IsSequence() || node.size() == 0) {
    fail(node, path, fmt::format("must be a non-empty list of names, got {}", shown(node)));
  }
  std::vector<std::string> out;
  for (std::size_t i = 0; i < node.size(); ++i) out.push_back(string(node[i], index_path(path, i)));
  return out;
}

}  // namespace pedilab

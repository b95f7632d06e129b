#pragma once
// Reading YAML settings files (scenarios, experiments, robot settings) with errors that name the
// place: `file:line: key: reason`. Keys are reported as paths, e.g. `steps[2].target`. Unknown
// and duplicate keys are errors: a typo must not pass silently.

#include <cstddef>
#include <filesystem>
#include <initializer_list>
#include <optional>
#include <span>
#include <stdexcept>
#include <string>
#include <utility>
#include <string_view>
#include <vector>

#include <yaml-cpp/yaml.h>

namespace pedilab {

class ConfigError : public std::runtime_error {
  using std::runtime_error::runtime_error;
};

class YamlReader {
 public:
  // Parses `text` (the contents of `file`, which is used in messages only). Throws ConfigError.
  YamlReader(std::string file, const std::string& text);
  // Reads and parses a file. Throws ConfigError (also when it cannot be read).
  static YamlReader from_file(const std::filesystem::path& path);

  const YAML::Node& root() const { return root_; }
  const std::string& file() const { return file_; }

  [[noreturn]] void fail(const YAML::Node& at, const std::string& key, const std::string& reason) const;

  // The node must be a map whose keys are all in `allowed` (each at most once).
  void expect_map(const YAML::Node& node, const std::string& path, std::span<const std::string_view> allowed) const;
  void expect_map(const YAML::Node& node, const std::string& path,
                  std::initializer_list<std::string_view> allowed) const {
    expect_map(node, path, std::span<const std::string_view>(allowed.begin(), allowed.size()));
  }
  // node[key] if present; `path` is the map's own path.
  std::optional<YAML::Node> optional(const YAML::Node& map, const std::string& path,
                                     const std::string& key) const;
  YAML::Node required(const YAML::Node& map, const std::string& path, const std::string& key) const;

  double number(const YAML::Node& node, const std::string& path) const;  // finite
  double positive(const YAML::Node& node, const std::string& path) const;
  double non_negative(const YAML::Node& node, const std::string& path) const;
  double within(const YAML::Node& node, const std::string& path, double least, double most) const;  // [least, most]
  // [lower, upper] with lower <= upper, or a number v for [v, v]; both within [least, most].
  std::pair<double, double> range(const YAML::Node& node, const std::string& path, double least, double most) const;
  int integer(const YAML::Node& node, const std::string& path) const;
  std::string string(const YAML::Node& node, const std::string& path) const;
  bool boolean(const YAML::Node& node, const std::string& path) const;
  // A sequence of exactly `size` finite numbers (or, with size 0, any length >= 1).
  std::vector<double> numbers(const YAML::Node& node, const std::string& path, std::size_t size) const;
  std::vector<std::string> strings(const YAML::Node& node, const std::string& path) const;

 private:
  std::string file_;
  YAML::Node root_;
};

std::string child_path(const std::string& parent, const std::string& key);
std::string index_path(const std::string& parent, std::size_t index);

}  // namespace pedilab

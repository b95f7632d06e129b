#include "core/config/option_reader.hpp"

#include <cstdlib>

#include <fmt/format.h>

namespace pedilab {

namespace {

std::string known_keys(const OptionDescriptors& d) {
  return d.all().empty() ? std::string("this planner has no options") : fmt::format("known: {}", fmt::join(d.keys(), ", "));
}

// The value of scalar `text` for option `d`; empty reason on success.
std::pair<double, std::string> parse_value(const OptionDescriptor& d, const std::string& text) {
  if (d.kind == OptionKind::Flag) {
    if (text == "true") return {1.0, ""};
    if (text == "false") return {0.0, ""};
    return {0.0, fmt::format("must be true or false, got '{}'", text)};
  }
  char* end = nullptr;
  const double v = std::strtod(text.c_str(), &end);
  if (text.empty() || end != text.c_str() + text.size()) return {0.0, fmt::format("must be a number, got '{}'", text)};
  return {v, option_value_problem(d, v)};
}

void read_into(const YamlReader& r, const YAML::Node& map, const std::string& path, const std::string& prefix,
               const OptionDescriptors& descriptors, OptionValues& out) {
  if (!map.IsMap()) r.fail(map, path, "must be a map of options");
  for (const auto& item : map) {
    if (!item.first.IsScalar()) r.fail(item.first, path, "keys must be plain names");
    const std::string key = prefix.empty() ? item.first.Scalar() : prefix + "." + item.first.Scalar();
    const std::string key_path = child_path(path, item.first.Scalar());
    if (out.find(key)) r.fail(item.first, key_path, "given twice");
    if (item.second.IsMap()) {
      read_into(r, item.second, key_path, key, descriptors, out);
      continue;
    }
    const OptionDescriptor* d = descriptors.find(key);
    if (!d) r.fail(item.first, key_path, fmt::format("unknown option ({})", known_keys(descriptors)));
    out.set(key, read_option_value(r, item.second, key_path, *d));
  }
}

}  // namespace

double read_option_value(const YamlReader& r, const YAML::Node& node, const std::string& path,
                         const OptionDescriptor& d) {
  if (!node.IsScalar()) r.fail(node, path, "must be a single value");
  const auto [value, problem] = parse_value(d, node.Scalar());
  if (!problem.empty()) r.fail(node, path, problem);
  return value;
}

OptionValues read_option_values(const YamlReader& reader, const YAML::Node& map, const std::string& path,
                                const OptionDescriptors& descriptors) {
  OptionValues out;
  read_into(reader, map, path, "", descriptors, out);
  return out;
}

OptionValues read_options_file(const std::filesystem::path& path, const OptionDescriptors& descriptors) {
  const YamlReader reader = YamlReader::from_file(path);
  return read_option_values(reader, reader.root(), "", descriptors);
}

void apply_option_assignment(std::string_view assignment, const OptionDescriptors& descriptors, OptionValues& values) {
  const std::size_t eq = assignment.find('=');
  if (eq == std::string_view::npos || eq == 0) {
    throw OptionError(std::string(assignment), "must be key=value");
  }
  const std::string key(assignment.substr(0, eq));
  const OptionDescriptor* d = descriptors.find(key);
  if (!d) throw OptionError(key, fmt::format("unknown option ({})", known_keys(descriptors)));
  const auto [value, problem] = parse_value(*d, std::string(assignment.substr(eq + 1)));
  if (!problem.empty()) throw OptionError(key, problem);
  values.set(key, value);
}

}  // namespace pedilab

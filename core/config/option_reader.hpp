#pragma once
// Planner options from YAML (an options file, or the `options:` of an experiment's planner
// variant) and from `key=value` assignments on the command line, checked against the planner's
// descriptors: unknown keys, non-numbers and values out of range fail with `file:line: key: reason`.
//
// An options map may nest: `weights: {qe: 1}` is the option `weights.qe`. Flags take true/false.

#include <string>
#include <string_view>

#include "core/config/yaml_reader.hpp"
#include "core/planning/options.hpp"

namespace pedilab {

// The options set in `map` (only those; resolve them with OptionDescriptors::resolve). `path` is
// the map's own path in the file, for messages ("" for a whole options file).
OptionValues read_option_values(const YamlReader& reader, const YAML::Node& map, const std::string& path,
                                const OptionDescriptors& descriptors);

// One option's value at `node` (a scalar), checked; fails at the node's line naming `path`.
double read_option_value(const YamlReader& reader, const YAML::Node& node, const std::string& path,
                         const OptionDescriptor& descriptor);

// An options file: a YAML map of options.
OptionValues read_options_file(const std::filesystem::path& path, const OptionDescriptors& descriptors);

// One `key=value` (CLI `--option`); throws OptionError naming the key.
void apply_option_assignment(std::string_view assignment, const OptionDescriptors& descriptors, OptionValues& values);

}  // namespace pedilab

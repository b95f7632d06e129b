// The arguments plan, drive and check_planner share: a scenario as a path or a dict, a planner
// (and drive's stabiliser and stepping layer) with its options dict.
#include <fmt/format.h>

#include "core/config/yaml_reader.hpp"
#include "python/bindings.hpp"
#include "python/json_convert.hpp"

namespace pedilab::python {

std::filesystem::path path_argument(const py::handle& value) {
  if (value.is_none()) return {};
  return py::module_::import("os").attr("fspath")(value).cast<std::string>();
}

std::pair<Scenario, std::string> load_scenario_argument(const py::handle& scenario) {
  if (py::isinstance<py::dict>(scenario)) {
    // JSON is YAML: the dict goes through the scenario file reader, so it is read and checked
    // exactly like a file (its messages name the key, e.g. `steps[2].target`).
    const std::string source = "scenario (dict)";
    return {parse_scenario(to_json(scenario, "").dump(1), source), source};
  }
  const std::filesystem::path path = path_argument(scenario);
  return {load_scenario(path), path.string()};
}

OptionValues option_values_argument(const py::handle& options, const std::string& key) {
  OptionValues values;
  if (options.is_none()) return values;
  if (!py::isinstance<py::dict>(options)) throw ConfigError(fmt::format("{}: must be a dict of option: number", key));
  for (const auto& [name, value] : options.cast<py::dict>()) {
    const std::string k = py::str(name).cast<std::string>();
    if (!(py::isinstance<py::float_>(value) || py::isinstance<py::int_>(value) || py::hasattr(value, "__float__"))) {
      throw ConfigError(fmt::format("{}: {}: must be a number, got {}", key, k, py::repr(value).cast<std::string>()));
    }
    values.set(k, value.cast<double>());
  }
  return values;
}

PlannerChoice planner_choice(const std::string& name, const py::handle& options) {
  PlannerChoice choice;
  choice.name = name;
  choice.values = option_values_argument(options, "options");
  return choice;
}

StabiliserChoice stabiliser_choice(const py::handle& name, const py::handle& options) {
  StabiliserChoice choice;
  if (!name.is_none()) {
    if (!py::isinstance<py::str>(name)) {
      throw ConfigError(fmt::format("stabiliser: must be a name or None, got {}", py::repr(name).cast<std::string>()));
    }
    choice.name = name.cast<std::string>();
    if (choice.name.empty()) throw ConfigError("stabiliser: must be a name or None (the robot's), got ''");
  }
  choice.values = option_values_argument(options, "stabiliser_options");
  return choice;
}

SteppingChoice stepping_choice(const py::handle& name, const py::handle& options) {
  SteppingChoice choice;
  if (!name.is_none()) {
    if (!py::isinstance<py::str>(name)) {
      throw ConfigError(fmt::format("stepping: must be a name or None, got {}", py::repr(name).cast<std::string>()));
    }
    choice.name = name.cast<std::string>();
    if (choice.name.empty()) throw ConfigError("stepping: must be a name or None (none), got ''");
  }
  choice.values = option_values_argument(options, "stepping_options");
  return choice;
}

}  // namespace pedilab::python

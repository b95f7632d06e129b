#pragma once
// The planner a command is told to use: its registered name and its options, from an options
// file (`--planner-options FILE.yaml`) and `--option key=value` assignments (applied after the
// file's), configured for the robot's planner settings. Shared by `pedilab plan` and `drive`.

#include <filesystem>
#include <memory>
#include <string>
#include <vector>

#include "core/planning/options.hpp"
#include "core/planning/planner.hpp"
#include "core/planning/registry.hpp"

namespace pedilab {

struct PlannerChoice {
  std::string name = "bcr";
  std::filesystem::path options_file;    // empty: none
  std::vector<std::string> assignments;  // each key=value
  OptionValues values;                    // applied last (the Python module's options dict)
};

struct ConfiguredPlanner {
  const PlannerRegistry::Entry* entry = nullptr;
  OptionValues options;  // every option, resolved
  std::unique_ptr<const Planner> planner;
};

// Throws ConfigError naming the flag (or file:line) and the key: an unknown planner, an options
// file that cannot be read or names an unknown option, a value out of range.
ConfiguredPlanner configure_planner(const PlannerChoice& choice, const PlannerSettings& settings,
                                    const Registries& registries);

}  // namespace pedilab

#pragma once
#include <iosfwd>

#include <nlohmann/json.hpp>

#include "core/planning/registry.hpp"

namespace pedilab {

struct ListOptions {
  bool options = false;  // each planner's options: key, default, range, meaning
  bool json = false;     // everything as one JSON object (names, descriptions, traits, options)
};

// `pedilab list`: every registered interval solver and planner with its family and description.
int run_list(const ListOptions& options, std::ostream& out);

// What `pedilab list --json` prints: {"interval_solvers": [...], "planners": [...]}, each entry
// with name, description, traits and options (the Python module's planner_info too).
nlohmann::json registries_json(const Registries& registries);

}  // namespace pedilab

#pragma once
#include <iosfwd>

#include <nlohmann/json.hpp>

#include "core/planning/registry.hpp"

namespace pedilab {

struct ListOptions {
  bool options = false;  // each planner's, stabiliser's and stepping layer's options: key, default, range, meaning
  bool json = false;     // everything as one JSON object (names, descriptions, traits, options)
};

// `pedilab list`: every registered interval solver, planner (with its family), stabiliser (feedback
// or open loop) and stepping layer (what it moves) with its description.
int run_list(const ListOptions& options, std::ostream& out);

// What `pedilab list --json` prints: {"interval_solvers": [...], "planners": [...], "stabilisers":
// [...], "stepping": [...]}, each entry with name, description, traits and options (the Python
// module's planner_info and stabiliser_info too). A stabiliser's traits: reference, feedback; a
// stepping layer's: reference, feedback, moves_timing.
nlohmann::json registries_json(const Registries& registries);

}  // namespace pedilab
